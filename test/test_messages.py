# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""Tests of the pure message conversions in twinhull_ros.node.messages (no ROS graph)."""

import math

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
import pytest
from rclpy.serialization import deserialize_message

from twinhull_ros.node import messages
from twinhull_ros.predict.criteria import CriterionCheck
from twinhull_ros.predict.predictor import Prediction, ResponseStatistics
from twinhull_ros.rao.database import LOAD_NAMES, MOTION_NAMES
from twinhull_ros.seastate.spectra import SeaState

STAMP = Time(sec=12, nanosec=345)
FRAME = 'hull_frame'


def statistics(significant_amplitude, unit='m'):
    """Return ResponseStatistics with a given significant amplitude (consistent moments)."""
    m0 = (significant_amplitude / 2.0) ** 2
    return ResponseStatistics(m0=m0, m2=m0, m4=m0, rms=math.sqrt(m0),
                              significant_amplitude=significant_amplitude,
                              zero_crossing_period_s=2.0 * math.pi,
                              most_probable_maximum=3.0 * math.sqrt(m0), unit=unit)


def odometry(yaw_rad, speed_m_s=1.5):
    """Odometry of a ship with ENU yaw ``yaw_rad`` and body-x speed ``speed_m_s``."""
    message = Odometry()
    message.pose.pose.orientation.z = math.sin(yaw_rad / 2.0)
    message.pose.pose.orientation.w = math.cos(yaw_rad / 2.0)
    message.twist.twist.linear.x = speed_m_s
    return message


def distinct_prediction():
    """Return a Prediction whose every response has its own significant amplitude."""
    names = MOTION_NAMES + LOAD_NAMES
    amplitudes = {name: 1.0 + index for index, name in enumerate(names)}
    checks = (
        CriterionCheck('roll_rms', 0.05, 0.1, 0.5, 'OK', 'rad', 'roll RMS'),
        CriterionCheck('bridge.vertical_acceleration_rms', 1.8, 1.96, 0.918, 'WARN',
                       'm/s^2', 'vertical acceleration RMS at the bridge'),
        CriterionCheck('slamming_probability', 0.05, 0.03, 1.667, 'ERROR', '1',
                       'slamming probability'),
    )
    return Prediction(
        ok=True, message='',
        motions={name: statistics(amplitudes[name]) for name in MOTION_NAMES},
        accelerations={'bridge': {'x': statistics(0.1), 'y': statistics(0.2),
                                  'z': statistics(0.3)},
                       'lab': {'x': statistics(0.4), 'y': statistics(0.5),
                               'z': statistics(0.6)}},
        relative_motions={'bridge': statistics(0.07)},
        slamming_probability={'bridge': 0.05},
        loads={name: statistics(amplitudes[name], 'N') for name in LOAD_NAMES},
        checks=checks,
        inputs={},
    )


# --- sea state ------------------------------------------------------------------------

def test_sea_state_three_elements_uses_the_defaults():
    sea_state, wave_from_deg = messages.sea_state_from_array([2.5, 9.0, 45.0])
    assert sea_state == SeaState(significant_wave_height_m=2.5, peak_period_s=9.0)
    assert wave_from_deg == 45.0


def test_sea_state_optional_gamma_and_spreading():
    sea_state, _ = messages.sea_state_from_array([2.5, 9.0, 45.0, 1.0, 12.0])
    assert sea_state.gamma == 1.0
    assert sea_state.spreading_s == 12.0
    sea_state, _ = messages.sea_state_from_array([2.5, 9.0, 45.0, 2.0])
    assert sea_state.gamma == 2.0
    assert sea_state.spreading_s is None


def test_sea_state_direction_is_wrapped():
    assert messages.sea_state_from_array([1.0, 8.0, -90.0])[1] == 270.0
    assert messages.sea_state_from_array([1.0, 8.0, 360.0])[1] == 0.0


@pytest.mark.parametrize('data, reason', [
    ([1.0, 8.0], 'has 2 elements'),
    ([1.0, 8.0, 0.0, 3.3, 10.0, 1.0], 'has 6 elements'),
    ([], 'has 0 elements'),
    ([math.nan, 8.0, 0.0], 'significant_wave_height_m is nan'),
    ([1.0, math.inf, 0.0], 'peak_period_s is inf'),
    ([1.0, 8.0, -math.inf], 'wave_from_deg is -inf'),
    ([1.0, 8.0, 0.0, math.nan], 'gamma is nan'),
    ([1.0, 8.0, 0.0, 3.3, math.nan], 'spreading_s is nan'),
    ([-1.0, 8.0, 0.0], 'Hs'),
    ([0.0, 8.0, 0.0], 'Hs'),
    ([1000.0, 8.0, 0.0], 'Hs'),
    ([1.0, -8.0, 0.0], 'Tp'),
    ([1.0, 1.0e4, 0.0], 'Tp'),
    ([1.0, 8.0, 1.0e6], 'wave_from_deg is 1000000.0, outside'),
    ([1.0, 8.0, 0.0, 50.0], 'gamma'),
    ([1.0, 8.0, 0.0, 3.3, 0.0], 'spreading'),
])
def test_bad_sea_state_is_rejected_with_its_reason(data, reason):
    with pytest.raises(ValueError, match=reason):
        messages.sea_state_from_array(data)


# --- navigation -----------------------------------------------------------------------

@pytest.mark.parametrize('yaw_deg, heading_deg', [
    (90.0, 0.0),     # ENU yaw 90 deg points north
    (0.0, 90.0),     # ENU yaw 0 points east
    (180.0, 270.0),  # west
    (-90.0, 180.0),  # south
    (45.0, 45.0),    # north-east
])
def test_odometry_heading_is_from_the_enu_yaw(yaw_deg, heading_deg):
    speed_m_s, heading = messages.navigation_from_odometry(
        odometry(math.radians(yaw_deg), 2.25))
    assert speed_m_s == 2.25
    assert 0.0 <= heading < 360.0
    assert abs((heading - heading_deg + 180.0) % 360.0 - 180.0) < 1e-9


def test_odometry_speed_is_body_x_through_the_water():
    message = odometry(math.radians(90.0), 1.5)
    message.twist.twist.linear.y = 9.0  # leeway must not count as speed
    assert messages.navigation_from_odometry(message)[0] == 1.5


@pytest.mark.parametrize('field, value, reason', [
    ('speed', math.nan, 'speed .* is nan'),
    ('speed', 400.0, 'beyond'),
    ('orientation', (0.0, 0.0, 0.0, 0.0), 'norm'),
    ('orientation', (0.0, 0.0, math.nan, 1.0), 'orientation.z is nan'),
    ('orientation', (0.0, 0.0, 2.0, 2.0), 'norm'),
])
def test_bad_odometry_is_rejected_with_its_reason(field, value, reason):
    message = odometry(0.3)
    if field == 'speed':
        message.twist.twist.linear.x = value
    else:
        orientation = message.pose.pose.orientation
        orientation.x, orientation.y, orientation.z, orientation.w = value
    with pytest.raises(ValueError, match=reason):
        messages.navigation_from_odometry(message)


def test_twist_speed():
    twist = Twist()
    twist.linear.x = 0.75
    assert messages.speed_from_twist(twist) == 0.75
    twist.linear.x = -math.inf
    with pytest.raises(ValueError, match='is -inf'):
        messages.speed_from_twist(twist)


# --- prediction -> messages -----------------------------------------------------------

def typed_messages(prediction, stamp, frame_id, reuse=None):
    """Every output of ``prediction`` as a typed message: (kind, point) -> message."""
    reuse = reuse or {}
    return {(kind, point): messages.typed_output(kind, values, stamp, frame_id,
                                                 reuse.get((kind, point)))
            for kind, point, values in messages.output_values(prediction)}


def test_motion_messages_fields():
    prediction = distinct_prediction()
    typed = typed_messages(prediction, STAMP, FRAME)
    translation, rotation = typed[('translation', None)], typed[('rotation', None)]
    significant = {name: s.significant_amplitude for name, s in prediction.motions.items()}
    assert (translation.vector.x, translation.vector.y, translation.vector.z) == (
        0.0, significant['sway'], significant['heave'])
    assert (rotation.vector.x, rotation.vector.y, rotation.vector.z) == (
        significant['roll'], significant['pitch'], significant['yaw'])
    for message in (translation, rotation):
        assert message.header.frame_id == FRAME
        assert message.header.stamp == STAMP


def test_acceleration_messages_per_point():
    prediction = distinct_prediction()
    accelerations = {point: message for (kind, point), message in
                     typed_messages(prediction, STAMP, FRAME).items() if kind == 'acceleration'}
    assert sorted(accelerations) == ['bridge', 'lab']
    for point, message in accelerations.items():
        expected = prediction.accelerations[point]
        linear = message.accel.linear
        assert (linear.x, linear.y, linear.z) == tuple(
            expected[axis].significant_amplitude for axis in 'xyz')
        assert (message.accel.angular.x, message.accel.angular.y,
                message.accel.angular.z) == (0.0, 0.0, 0.0)
        assert message.header.frame_id == FRAME


def test_load_messages_fields():
    prediction = distinct_prediction()
    typed = typed_messages(prediction, STAMP, FRAME)
    bridge, midship = typed[('bridge', None)], typed[('midship', None)]
    loads = {name: s.significant_amplitude for name, s in prediction.loads.items()}
    assert bridge.wrench.force.y == loads['split_force']
    assert bridge.wrench.torque.x == loads['split_moment']
    assert bridge.wrench.torque.y == loads['pitch_connecting_moment']
    assert (bridge.wrench.force.x, bridge.wrench.force.z, bridge.wrench.torque.z) == (0, 0, 0)
    assert midship.wrench.force.z == loads['vertical_shear_force']
    assert midship.wrench.torque.y == loads['vertical_bending_moment']
    assert (midship.wrench.force.x, midship.wrench.force.y, midship.wrench.torque.x,
            midship.wrench.torque.z) == (0, 0, 0, 0)


def test_criterion_statuses_carry_level_value_limit_ratio():
    prediction = distinct_prediction()
    statuses = messages.criterion_statuses(prediction.checks, 'predictor: ', 'TW1')
    assert [status.level for status in statuses] == [
        DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR]
    assert all(isinstance(status.level, bytes) for status in statuses)
    for status, check in zip(statuses, prediction.checks):
        values = {pair.key: pair.value for pair in status.values}
        assert status.name == f'predictor: criterion {check.name}'
        assert status.hardware_id == 'TW1'
        assert float(values['value']) == pytest.approx(check.value, rel=1e-6)
        assert float(values['limit']) == pytest.approx(check.limit, rel=1e-6)
        assert float(values['ratio']) == pytest.approx(check.ratio, rel=1e-6)
        assert values['unit'] == check.unit
        assert status.message.startswith(check.level)


def test_stale_and_held_criteria_are_marked():
    checks = distinct_prediction().checks
    stale = messages.criterion_statuses(checks, '', note='inputs stale', stale=True)
    assert {status.level for status in stale} == {DiagnosticStatus.STALE}
    assert all(status.message.endswith('; inputs stale') for status in stale)


def test_input_status_and_worst_level():
    ok = messages.input_status('sea_state', 'OK', 'fine', 'p: ', values=(('age_s', 0.5),))
    stale = messages.input_status('navigation', 'STALE', 'old', 'p: ')
    error = messages.input_status('database', 'ERROR', 'bad', 'p: ')
    assert ok.name == 'p: input sea_state'
    assert [(pair.key, pair.value) for pair in ok.values] == [('age_s', '0.5')]
    assert messages.worst_level([ok]) == DiagnosticStatus.OK
    assert messages.worst_level([ok, error]) == DiagnosticStatus.ERROR
    assert messages.worst_level([ok, error, stale]) == DiagnosticStatus.STALE
    assert messages.worst_level([]) == DiagnosticStatus.OK
    array = messages.diagnostic_array([ok, stale], STAMP)
    assert array.header.stamp == STAMP
    assert [status.name for status in array.status] == [
        'p: input sea_state', 'p: input navigation']


def test_reused_messages_are_refilled_not_mixed():
    first = distinct_prediction()
    typed = typed_messages(first, STAMP, FRAME)
    translation, rotation = typed[('translation', None)], typed[('rotation', None)]
    lab, bridge = typed[('acceleration', 'lab')], typed[('bridge', None)]
    doubled = Prediction(
        ok=True, message='',
        motions={name: statistics(2.0 * s.significant_amplitude)
                 for name, s in first.motions.items()},
        accelerations={point: {axis: statistics(2.0 * s.significant_amplitude)
                               for axis, s in components.items()}
                       for point, components in first.accelerations.items()},
        loads={name: statistics(2.0 * s.significant_amplitude)
               for name, s in first.loads.items()})
    later = Time(sec=99)
    again = typed_messages(doubled, later, FRAME, reuse=typed)
    assert again[('translation', None)] is translation
    assert again[('rotation', None)] is rotation
    assert translation.vector.z == 2.0 * first.motions['heave'].significant_amplitude
    assert rotation.vector.x == 2.0 * first.motions['roll'].significant_amplitude
    assert translation.header.stamp == later
    assert again[('acceleration', 'lab')] is lab
    assert lab.accel.linear.z == 2.0 * 0.6
    assert again[('bridge', None)] is bridge
    assert bridge.wrench.force.y == 2.0 * first.loads['split_force'].significant_amplitude


def test_output_values_order_and_content():
    prediction = distinct_prediction()
    outputs = messages.output_values(prediction)
    assert [(kind, point) for kind, point, _ in outputs] == [
        ('translation', None), ('rotation', None), ('acceleration', 'bridge'),
        ('acceleration', 'lab'), ('bridge', None), ('midship', None)]
    values = {(kind, point): values for kind, point, values in outputs}
    loads = {name: s.significant_amplitude for name, s in prediction.loads.items()}
    assert values[('midship', None)] == [loads['vertical_shear_force'],
                                         loads['vertical_bending_moment']]
    assert values[('acceleration', 'lab')] == [0.4, 0.5, 0.6]


@pytest.mark.parametrize('frame_id', [FRAME, 'b', 'a_much_longer_body_frame_name'])
def test_serialized_outputs_equal_the_typed_messages(frame_id):
    prediction = distinct_prediction()
    typed = typed_messages(prediction, STAMP, frame_id)
    outputs = messages.output_values(prediction)
    assert len(outputs) == len(typed)
    for kind, point, values in outputs:
        writer = messages.serialized_output(kind, frame_id)
        data = writer.serialize(STAMP.sec, STAMP.nanosec, values)
        assert deserialize_message(data, writer.message_type) == typed[(kind, point)]
