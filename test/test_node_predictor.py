# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
End-to-end tests of the node ``predictor`` in one process (launch-free, own Context each).

The node runs over a synthetic RAO database whose responses depend asymmetrically on the
wave heading (so that a wrong β convention changes every output) and a small profile; each
test publishes inputs from a tester node and compares what comes back with what
``Predictor.predict`` gives directly for the same inputs.
"""

import math
import time

from conftest import spin_until
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import AccelStamped, TwistStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
import numpy as np
import pytest
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Float64MultiArray

from twinhull_ros.node import messages, predictor_node
from twinhull_ros.node.lifecycle import EXECUTOR_KINDS, EXECUTOR_SINGLE_THREADED, make_executor
from twinhull_ros.node.predictor_node import HOLDING_NOTE, LATCHED_QOS, PredictorNode
from twinhull_ros.node.serialized import SerializedLayoutError
from twinhull_ros.predict.navigation import relative_wave_heading_rad
from twinhull_ros.predict.predictor import Predictor, profile_from_mapping
from twinhull_ros.rao import database as rao_database
from twinhull_ros.seastate.spectra import SeaState

WAIT_S = 5.0
"""Deadline of every wait [s]."""

SPEEDS_M_S = (0.0, 1.0, 2.0)
"""Speed grid of the synthetic database [m/s] (TW1 model scale: Fn 0 to 0.32)."""

HEADING_COUNT = 36
"""Headings of the synthetic database (10° apart, so 0°, 90°, 180°, 270° are on the grid)."""

PROFILE = {
    'name': 'synthetic',
    'points': {
        'bridge': {'position_m': [1.2, 0.0, 0.45], 'air_gap_m': 0.1},
        'laboratory': {'position_m': [-0.4, 0.2, 0.35]},
    },
    'design_loads': {'split_force': 40.0, 'vertical_bending_moment': 30.0},
}
"""A small predictor profile: two points, two design loads, NORDFORSK defaults."""

OUTPUT_KEYS = ('translation', 'rotation', 'bridge', 'midship', 'acceleration/bridge',
               'acceleration/laboratory')
"""The outputs of one prediction (for the profile's two points)."""

GOOD_SEA_STATE = [0.06, 1.5, 30.0, 3.3, 8.0]
"""Hs [m], Tp [s], waves from [deg], gamma, spreading s (TW1 model scale)."""


def synthetic_database():
    """Return RAOs with a resonant frequency shape and a heading factor with no symmetry."""
    omega = np.linspace(1.0, 14.0, 40)
    heading = rao_database.uniform_heading_grid(HEADING_COUNT)
    speed = np.array(SPEEDS_M_S)
    names = rao_database.REQUIRED_RESPONSES
    shape = 1.0 / (1.0 + ((omega - 5.0) / 2.0) ** 2)
    rao = np.zeros((speed.size, heading.size, len(names), omega.size), complex)
    for index in range(len(names)):
        # 2 + cos β + 0.5 sin β: different at 0°, 90°, 180° and 270°
        direction = 2.0 + np.cos(heading) + 0.5 * np.sin(heading + 0.3 * index)
        rao[:, :, index, :] = ((1.0 + 0.2 * speed)[:, None, None] * direction[None, :, None]
                               * shape[None, None, :] * (0.5 + index) * np.exp(0.4j * index))
    metadata = rao_database.database_metadata(
        vessel={'name': 'synthetic twin hull', 'length_m': 4.0}, interaction_model='none',
        rho=1000.0, gravity=9.81, build_options={'synthetic': True})
    return rao_database.RaoDatabase(omega, heading, speed, tuple(names), rao,
                                    np.array([0.0, 0.0, 0.06]), metadata)


def synthetic_predictor():
    """Return the Predictor of the synthetic database and profile."""
    return Predictor(synthetic_database(), profile_from_mapping(PROFILE, source='test'))


def odometry(heading_deg, speed_m_s):
    """Odometry of a ship on compass heading ``heading_deg`` (ENU yaw = 90° − heading)."""
    message = Odometry()
    yaw_rad = math.radians(90.0 - heading_deg)
    message.pose.pose.orientation.z = math.sin(yaw_rad / 2.0)
    message.pose.pose.orientation.w = math.cos(yaw_rad / 2.0)
    message.twist.twist.linear.x = speed_m_s
    return message


def sea_state_of(data):
    """Return the SeaState of a (valid) sea-state array."""
    options = {}
    if len(data) > 3:
        options['gamma'] = data[3]
    if len(data) > 4:
        options['spreading_s'] = data[4]
    return SeaState(data[0], data[1], **options)


class GraphPeer(Node):
    """Publishes the inputs and keeps every output of the predictor."""

    def __init__(self, context, name='tester'):
        super().__init__(name, context=context)
        self.sea_state = self.create_publisher(Float64MultiArray, 'sea_state', 1)
        self.odom = self.create_publisher(Odometry, 'odom', 1)
        self.speed = self.create_publisher(TwistStamped, 'speed', 1)
        self.received = {}
        self.counts = {}
        self.diagnostics = []
        topics = {
            'translation': (Vector3Stamped, 'prediction/motion/translation'),
            'rotation': (Vector3Stamped, 'prediction/motion/rotation'),
            'bridge': (WrenchStamped, 'prediction/load/bridge'),
            'midship': (WrenchStamped, 'prediction/load/midship'),
            'acceleration/bridge': (AccelStamped, 'prediction/acceleration/bridge'),
            'acceleration/laboratory': (AccelStamped, 'prediction/acceleration/laboratory'),
        }
        for key, (message_type, topic) in topics.items():
            self.create_subscription(message_type, topic, self._keeper(key), LATCHED_QOS)
        self.create_subscription(DiagnosticArray, '/diagnostics', self.diagnostics.append,
                                 LATCHED_QOS)

    def _keeper(self, key):
        """Return a callback that keeps the last message of ``key`` and counts them."""
        def keep(message):
            self.received[key] = message
            self.counts[key] = self.counts.get(key, 0) + 1
        return keep

    def status(self, name):
        """Return the newest status whose name ends with ``name`` (None before any)."""
        for array in reversed(self.diagnostics):
            for status in array.status:
                if status.name.endswith(name):
                    return status
        return None


class Rig:
    """A predictor node, a tester node and one executor spinning both."""

    def __init__(self, context, parameters=(), predictor=None,
                 executor_kind=EXECUTOR_SINGLE_THREADED):
        self.predictor = predictor or synthetic_predictor()
        # every input gives its prediction at once unless a test sets a rate limit
        values = dict((('max_output_rate_hz', 0.0),) + tuple(parameters))
        overrides = [Parameter(name, value=value) for name, value in values.items()]
        self.node = PredictorNode(predictor=self.predictor, context=context,
                                  parameter_overrides=overrides)
        self.tester = GraphPeer(context)
        self.executor, used = make_executor(executor_kind, context=context)
        assert used == executor_kind, f'{executor_kind} executor unavailable'
        self.executor.add_node(self.node)
        self.executor.add_node(self.tester)
        assert self.spin_until(lambda: all(
            publisher.get_subscription_count() > 0 for publisher in (
                self.tester.sea_state, self.tester.odom, self.tester.speed))), 'no discovery'

    def spin_until(self, condition, timeout_s=WAIT_S):
        """Spin both nodes until ``condition()`` or the deadline; return whether it held."""
        return spin_until(self.executor, condition, timeout_s)

    def publish(self, sea_state=None, odom=None, speed=None):
        """Publish the given inputs (a list for the sea state, messages for the others)."""
        if sea_state is not None:
            self.tester.sea_state.publish(Float64MultiArray(data=[float(x) for x in sea_state]))
        if odom is not None:
            self.tester.odom.publish(odom)
        if speed is not None:
            self.tester.speed.publish(speed)

    def predict_until(self, expected, timeout_s=WAIT_S):
        """Spin until the translation output equals the one of Prediction ``expected``."""
        heave = expected.motions['heave'].significant_amplitude

        def arrived():
            received = self.tester.received
            message = received.get('translation')
            # all six outputs of one update carry the same stamp
            return (message is not None and message.vector.z == pytest.approx(heave, rel=1e-9)
                    and len(received) == len(OUTPUT_KEYS)
                    and all(other.header.stamp == message.header.stamp
                            for other in received.values()))
        return self.spin_until(arrived, timeout_s)

    def close(self):
        """Destroy the nodes and the executor."""
        self.executor.shutdown()
        self.tester.destroy_node()
        self.node.destroy_node()


@pytest.fixture(params=EXECUTOR_KINDS)
def rig_factory(ros_context, request):
    """Make Rigs in the test's Context, in each executor the node runs in; destroy them."""
    rigs = []

    def make(**options):
        options.setdefault('executor_kind', request.param)
        rigs.append(Rig(ros_context, **options))
        return rigs[-1]
    yield make
    for rig in rigs:
        rig.close()


def assert_outputs_equal(tester, prediction):
    """Every received output equals the significant values of ``prediction``."""
    def significant(group, name):
        return pytest.approx(group[name].significant_amplitude, rel=1e-9, abs=1e-15)
    received = tester.received
    motions = prediction.motions
    assert received['translation'].vector.x == 0.0
    assert received['translation'].vector.y == significant(motions, 'sway')
    assert received['translation'].vector.z == significant(motions, 'heave')
    assert received['rotation'].vector.x == significant(motions, 'roll')
    assert received['rotation'].vector.y == significant(motions, 'pitch')
    assert received['rotation'].vector.z == significant(motions, 'yaw')
    for point in ('bridge', 'laboratory'):
        linear = received[f'acceleration/{point}'].accel.linear
        components = prediction.accelerations[point]
        assert (linear.x, linear.y, linear.z) == tuple(
            significant(components, axis) for axis in 'xyz')
    loads = prediction.loads
    assert received['bridge'].wrench.force.y == significant(loads, 'split_force')
    assert received['bridge'].wrench.torque.x == significant(loads, 'split_moment')
    assert received['bridge'].wrench.torque.y == significant(loads, 'pitch_connecting_moment')
    assert received['midship'].wrench.force.z == significant(loads, 'vertical_shear_force')
    assert received['midship'].wrench.torque.y == significant(loads, 'vertical_bending_moment')


def test_end_to_end_outputs_equal_the_predictor(rig_factory):
    rig = rig_factory()
    heading_deg, speed_m_s = 75.0, 1.3
    expected = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), speed_m_s,
                                     relative_wave_heading_rad(GOOD_SEA_STATE[2], heading_deg))
    assert expected.ok, expected.message
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(heading_deg, speed_m_s))
    assert rig.predict_until(expected), 'no prediction for the published inputs'
    assert rig.spin_until(lambda: len(rig.tester.received) == len(OUTPUT_KEYS)), (
        sorted(rig.tester.received))
    assert_outputs_equal(rig.tester, expected)
    for message in rig.tester.received.values():
        assert message.header.frame_id == 'base_link'

    def criteria_arrived():
        status = rig.tester.status(f'criterion {expected.checks[0].name}')
        return status is not None and status.level != DiagnosticStatus.STALE
    assert rig.spin_until(criteria_arrived)
    for check in expected.checks:
        status = rig.tester.status(f'criterion {check.name}')
        values = {pair.key: pair.value for pair in status.values}
        assert float(values['value']) == pytest.approx(check.value, rel=1e-5)
        assert float(values['limit']) == pytest.approx(check.limit, rel=1e-5)
        assert float(values['ratio']) == pytest.approx(check.ratio, rel=1e-5)
        assert status.level == {'OK': DiagnosticStatus.OK, 'WARN': DiagnosticStatus.WARN,
                                'ERROR': DiagnosticStatus.ERROR}[check.level]
    for name in ('sea_state', 'navigation', 'database'):
        assert rig.tester.status(f'input {name}').level == DiagnosticStatus.OK


@pytest.mark.parametrize('wave_from_deg, beta_deg, mirror_deg', [
    (0.0, 180.0, 0.0),     # ship heading north, waves from north: head seas
    (90.0, 90.0, 270.0),   # waves from the east: from starboard
    (270.0, 270.0, 90.0),  # waves from the west: from port
    (180.0, 0.0, 180.0),   # waves from the south: following seas
])
def test_heading_conventions(rig_factory, wave_from_deg, beta_deg, mirror_deg):
    rig = rig_factory()
    sea_state = [0.06, 1.5, wave_from_deg]
    expected = rig.predictor.predict(sea_state_of(sea_state), 1.0, math.radians(beta_deg))
    mirrored = rig.predictor.predict(sea_state_of(sea_state), 1.0, math.radians(mirror_deg))
    # the synthetic database tells these headings apart, so a wrong convention fails
    assert (mirrored.motions['heave'].significant_amplitude
            != pytest.approx(expected.motions['heave'].significant_amplitude, rel=1e-3))
    # ENU yaw 90° = heading north
    rig.publish(sea_state=sea_state, odom=odometry(0.0, 1.0))
    assert rig.predict_until(expected), f'no prediction with beta = {beta_deg}'
    assert rig.spin_until(lambda: len(rig.tester.received) == len(OUTPUT_KEYS))
    assert_outputs_equal(rig.tester, expected)


def test_ship_heading_east_turns_the_waves(rig_factory):
    rig = rig_factory()
    sea_state = [0.06, 1.5, 0.0]
    # heading east (ENU yaw 0), waves from north: they come from port, beta = 270°
    expected = rig.predictor.predict(sea_state_of(sea_state), 1.0, math.radians(270.0))
    rig.publish(sea_state=sea_state, odom=odometry(90.0, 1.0))
    assert rig.predict_until(expected)


def test_speed_with_waves_relative_to_the_bow(rig_factory):
    rig = rig_factory(parameters=[('wave_direction_reference', 'bow')])
    sea_state = [0.06, 1.5, 90.0]  # from 90° clockwise from the bow: from starboard
    expected = rig.predictor.predict(sea_state_of(sea_state), 1.5, math.pi / 2.0)
    speed = TwistStamped()
    speed.twist.linear.x = 1.5
    rig.publish(sea_state=sea_state, speed=speed)
    assert rig.predict_until(expected)
    assert_outputs_equal(rig.tester, expected)


def test_speed_only_needs_the_bow_reference(rig_factory):
    rig = rig_factory()
    speed = TwistStamped()
    speed.twist.linear.x = 1.0
    rig.publish(sea_state=GOOD_SEA_STATE, speed=speed)

    def no_heading():
        status = rig.tester.status('input navigation')
        return status is not None and 'no heading' in status.message
    assert rig.spin_until(no_heading)
    assert rig.tester.status('input navigation').level == DiagnosticStatus.ERROR
    assert 'translation' not in rig.tester.received


BAD_INPUTS = [
    ('sea_state', [math.nan, 1.5, 0.0], 'significant_wave_height_m is nan'),
    ('sea_state', [0.06, math.inf, 0.0], 'peak_period_s is inf'),
    ('sea_state', [-0.06, 1.5, 0.0], 'Hs'),
    ('sea_state', [0.06, 500.0, 0.0], 'Tp'),
    ('sea_state', [50.0, 1.5, 0.0], 'Hs'),
    ('sea_state', [0.06, 1.5], 'has 2 elements'),
    ('sea_state', [0.06, 1.5, 0.0, 3.3, 8.0, 1.0], 'has 6 elements'),
    ('odom', (0.0, math.nan), 'speed .* is nan'),
    ('odom', (0.0, 900.0), 'beyond'),
    ('odom', (0.0, 3.5), 'outside the database range'),
    ('odom', (0.0, -0.5), 'outside the database range'),
    ('quaternion', (0.0, 0.0, 0.0, 0.0), 'norm'),
]
"""(input, bad value, expected reason): every kind of bad input the issue lists."""


@pytest.mark.parametrize('kind, value, reason', BAD_INPUTS)
def test_bad_input_is_reported_and_the_node_still_answers(rig_factory, kind, value, reason):
    rig = rig_factory()
    first = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.0,
                                  relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.predict_until(first)
    count = rig.tester.counts['translation']

    if kind == 'sea_state':
        rig.publish(sea_state=value)
    elif kind == 'odom':
        rig.publish(odom=odometry(*value))
    else:
        message = odometry(0.0, 1.0)
        orientation = message.pose.pose.orientation
        orientation.x, orientation.y, orientation.z, orientation.w = value
        rig.publish(odom=message)
    status_name = {'sea_state': 'input sea_state'}.get(kind, 'input navigation')
    if 'database range' in reason:
        status_name = 'input database'

    def reported():
        status = rig.tester.status(status_name)
        return status is not None and status.level == DiagnosticStatus.ERROR
    assert rig.spin_until(reported), f'no ERROR on {status_name}'
    status = rig.tester.status(status_name)
    assert re_search(reason, status.message), status.message
    assert status.message.endswith(HOLDING_NOTE)
    criterion = rig.tester.status(f'criterion {first.checks[0].name}')
    assert criterion.message.endswith(HOLDING_NOTE)
    # the outputs still hold the last good prediction
    rig.spin_until(lambda: False, 0.1)
    assert rig.tester.counts['translation'] == count
    assert_outputs_equal(rig.tester, first)

    # good inputs again: a new prediction, the input OK again
    recovered = [0.09, 1.7, 30.0]
    second = rig.predictor.predict(sea_state_of(recovered), 1.0,
                                   relative_wave_heading_rad(recovered[2], 0.0))
    rig.publish(sea_state=recovered, odom=odometry(0.0, 1.0))
    assert rig.predict_until(second), 'the node did not answer after the bad input'

    def healthy():
        status = rig.tester.status(status_name)
        return status is not None and status.level == DiagnosticStatus.OK
    assert rig.spin_until(healthy)


def re_search(pattern, text):
    """Whether regular expression ``pattern`` occurs in ``text``."""
    import re
    return re.search(pattern, text) is not None


def test_stale_inputs_are_reported_stale(rig_factory):
    sea_state_timeout_s = 4.0
    rig = rig_factory(parameters=[('input_timeout_s', 0.3),
                                  ('sea_state_timeout_s', sea_state_timeout_s),
                                  ('publish_rate_hz', 20.0)])
    expected = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.0,
                                     relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    published_s = time.monotonic()
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.predict_until(expected)

    def level(name):
        status = rig.tester.status(name)
        return None if status is None else status.level

    def timed_out(name):
        # STALE by age, not the 'never received' of the latched start-up diagnostics
        status = rig.tester.status(name)
        return (status is not None and status.level == DiagnosticStatus.STALE
                and 'timeout' in status.message)
    assert rig.spin_until(lambda: timed_out('input navigation'))
    # the sea state has its own, longer timeout (a loaded machine may take long to get here)
    if time.monotonic() - published_s < 0.5 * sea_state_timeout_s:
        assert level('input sea_state') == DiagnosticStatus.OK
    criterion = f'criterion {expected.checks[0].name}'
    assert rig.spin_until(lambda: level(criterion) == DiagnosticStatus.STALE)
    assert 'inputs stale' in rig.tester.status(criterion).message
    assert rig.spin_until(lambda: level('input sea_state') == DiagnosticStatus.STALE)
    assert 'timeout' in rig.tester.status('input sea_state').message
    # fresh inputs: OK again
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.spin_until(lambda: level('input navigation') == DiagnosticStatus.OK
                          and level('input sea_state') == DiagnosticStatus.OK
                          and level(criterion) != DiagnosticStatus.STALE)


def test_missing_inputs_are_stale_before_the_first_message(rig_factory):
    rig = rig_factory()
    assert rig.spin_until(lambda: rig.tester.status('input navigation') is not None)
    for name in ('sea_state', 'navigation'):
        status = rig.tester.status(f'input {name}')
        assert status.level == DiagnosticStatus.STALE
        assert 'no ' in status.message
    assert rig.tester.status('input database').level == DiagnosticStatus.OK


def test_late_subscriber_receives_the_latched_prediction(rig_factory, ros_context):
    rig = rig_factory()
    expected = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.0,
                                     relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.predict_until(expected)
    late = GraphPeer(ros_context, name='late_tester')
    rig.executor.add_node(late)
    try:
        assert rig.spin_until(
            lambda: len(late.received) == len(OUTPUT_KEYS) and late.diagnostics), (
            f'late subscriber got only {sorted(late.received)}')
        assert_outputs_equal(late, expected)
        assert late.status(f'criterion {expected.checks[0].name}') is not None
    finally:
        rig.executor.remove_node(late)
        late.destroy_node()


def test_frame_id_parameter(rig_factory):
    rig = rig_factory(parameters=[('frame_id', 'twinhull_body')])
    expected = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.0,
                                     relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.predict_until(expected)
    assert rig.tester.received['translation'].header.frame_id == 'twinhull_body'


def test_frame_id_changed_at_run_time_reaches_every_output(rig_factory):
    rig = rig_factory()
    first = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.0,
                                  relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.predict_until(first)
    result, = rig.node.set_parameters([Parameter('frame_id', value='hull_b')])
    assert result.successful, result.reason
    second = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.2,
                                   relative_wave_heading_rad(GOOD_SEA_STATE[2], 30.0))
    rig.publish(odom=odometry(30.0, 1.2))
    assert rig.predict_until(second)
    assert {message.header.frame_id for message in rig.tester.received.values()} == {
        'hull_b'}
    assert_outputs_equal(rig.tester, second)


def test_outputs_are_prepared_before_the_first_prediction(rig_factory):
    """Every output topic and serialized template exists at start-up and after a frame change."""
    rig = rig_factory()
    topics = {f'/prediction/acceleration/{point}' for point in rig.predictor.point_names} | {
        '/prediction/motion/translation', '/prediction/motion/rotation',
        '/prediction/load/bridge', '/prediction/load/midship'}

    def published_topics():
        return {name for name, _ in rig.node.get_publisher_names_and_types_by_node(
            rig.node.get_name(), rig.node.get_namespace())}
    assert rig.spin_until(lambda: topics <= published_topics()), published_topics()
    for frame_id in ('base_link', 'hull_b'):
        if frame_id != 'base_link':
            result, = rig.node.set_parameters([Parameter('frame_id', value=frame_id)])
            assert result.successful, result.reason
        writers = rig.node._serialized_outputs
        assert set(writers) == set(messages.OUTPUT_FIELDS) and all(writers.values())
        message = deserialize_message(writers['midship'].serialize(1, 2, (3.0, 4.0)),
                                      WrenchStamped)
        assert message.header.frame_id == frame_id
    assert rig.tester.counts.get('midship', 0) == 0  # nothing published before an input


def stamp_ns(message):
    """Return the header stamp of ``message`` [ns]."""
    return message.header.stamp.sec * 10 ** 9 + message.header.stamp.nanosec


def test_outputs_are_stamped_with_the_system_clock(rig_factory):
    rig = rig_factory()
    expected = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.0,
                                     relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    before_ns = time.time_ns()
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.predict_until(expected)
    after_ns = time.time_ns()
    assert before_ns <= stamp_ns(rig.tester.received['midship']) <= after_ns


def test_outputs_follow_sim_time(rig_factory):
    """With use_sim_time the stamps are the /clock time, not the system clock."""
    rig = rig_factory(parameters=[('use_sim_time', True)])
    clock = rig.tester.create_publisher(Clock, '/clock', 10)
    sim_time = Clock()
    sim_time.clock.sec, sim_time.clock.nanosec = 4321, 5000
    assert rig.spin_until(lambda: clock.get_subscription_count() > 0)
    clock.publish(sim_time)
    assert rig.spin_until(lambda: rig.node.get_clock().now().nanoseconds > 0)
    expected = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 1.0,
                                     relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, 1.0))
    assert rig.predict_until(expected)
    assert {stamp_ns(message) for message in rig.tester.received.values()} == {
        4321 * 10 ** 9 + 5000}


def test_outputs_fall_back_to_typed_messages(rig_factory, monkeypatch):
    """Where serialized templates cannot be made, the same outputs go out as typed ones."""
    def refuse(kind, frame_id):
        raise SerializedLayoutError(f'{kind}: refused by the test')
    monkeypatch.setattr(predictor_node.messages, 'serialized_output', refuse)
    rig = rig_factory()
    for heading_deg, speed_m_s in ((75.0, 1.3), (10.0, 0.8)):
        expected = rig.predictor.predict(
            sea_state_of(GOOD_SEA_STATE), speed_m_s,
            relative_wave_heading_rad(GOOD_SEA_STATE[2], heading_deg))
        rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(heading_deg, speed_m_s))
        assert rig.predict_until(expected)
        assert_outputs_equal(rig.tester, expected)
    assert rig.node._serialized_outputs and not any(rig.node._serialized_outputs.values())


def test_fast_inputs_are_merged_at_the_output_rate_limit(rig_factory):
    rate_hz = 4.0
    rig = rig_factory(parameters=[('max_output_rate_hz', rate_hz)])
    rig.publish(sea_state=GOOD_SEA_STATE)
    speeds = np.linspace(0.2, 1.8, 30)
    start = None
    for speed in speeds:
        rig.publish(odom=odometry(0.0, float(speed)))
        start = start or rig.node.get_clock().now()
        rig.spin_until(lambda: False, 0.02)  # about 50 Hz navigation
    last = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), float(speeds[-1]),
                                 relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    # the newest input wins, at most 1/rate after it arrived
    assert rig.predict_until(last, 2.0 / rate_hz + 1.0)
    elapsed_s = (rig.node.get_clock().now() - start).nanoseconds * 1e-9
    count = rig.tester.counts['translation']
    assert 2 <= count <= elapsed_s * rate_hz + 2, (count, elapsed_s)
    assert count < len(speeds) / 2


def test_default_is_the_shipped_tw1_database(ros_context):
    from twinhull_ros.node.predictor_node import DEFAULT_DATABASE, DEFAULT_PROFILE
    from twinhull_ros.node.predictor_node import shipped_file
    from twinhull_ros.predict.predictor import load_profile

    database_path, profile_path = shipped_file(DEFAULT_DATABASE), shipped_file(DEFAULT_PROFILE)
    assert database_path.name == 'tw1.npz' and database_path.exists()
    # the same files the node is expected to load by default, loaded here directly
    predictor = Predictor(rao_database.load_database(str(database_path)),
                          load_profile(str(profile_path)))
    node = PredictorNode(context=ros_context, parameter_overrides=[
        Parameter('max_output_rate_hz', value=0.0)])
    assert node._database_path == database_path
    assert node._profile_path == profile_path
    rig = Rig.__new__(Rig)
    rig.predictor, rig.node = predictor, node
    rig.tester = GraphPeer(ros_context)
    rig.executor = SingleThreadedExecutor(context=ros_context)
    rig.executor.add_node(node)
    rig.executor.add_node(rig.tester)
    try:
        sea_state, heading_deg, speed_m_s = [0.08, 1.6, 5.0, 3.3], 275.0, 0.0  # beam seas
        expected = predictor.predict(sea_state_of(sea_state), speed_m_s,
                                     relative_wave_heading_rad(sea_state[2], heading_deg))
        assert expected.ok, expected.message
        assert rig.spin_until(lambda: rig.tester.odom.get_subscription_count() > 0
                              and rig.tester.sea_state.get_subscription_count() > 0)
        rig.publish(sea_state=sea_state, odom=odometry(heading_deg, speed_m_s))
        # the shipped profile names the bridge and the laboratory too
        assert rig.predict_until(expected), 'no prediction from the shipped database'
        assert_outputs_equal(rig.tester, expected)
    finally:
        rig.close()


def test_small_sternway_is_predicted_at_zero_speed(rig_factory):
    """A log reading -0.05 m/s at rest gives the zero-speed prediction, not an error."""
    rig = rig_factory()
    expected = rig.predictor.predict(sea_state_of(GOOD_SEA_STATE), 0.0,
                                     relative_wave_heading_rad(GOOD_SEA_STATE[2], 0.0))
    rig.publish(sea_state=GOOD_SEA_STATE, odom=odometry(0.0, -0.05))
    assert rig.predict_until(expected)
