# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Pure conversions between ROS 2 messages and the predictor's physics objects.

Nothing here creates a node, a publisher or a clock: every function takes message objects
(or plain numbers) and returns message objects (or plain numbers), so that each conversion
is tested without a running ROS graph. Frames, fields and units are documented in
``docs/ros_interface.md``; the conventions are those of ``docs/conventions.md``.
"""

import math

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import AccelStamped, Vector3Stamped, WrenchStamped

from twinhull_ros.node.serialized import assign_fields, SerializedMessage
from twinhull_ros.predict.navigation import heading_deg_from_enu_yaw, yaw_from_quaternion
from twinhull_ros.predict.predictor import significant_amplitudes
from twinhull_ros.seastate.spectra import SeaState, validate_sea_state

SEA_STATE_FIELDS = ('significant_wave_height_m', 'peak_period_s', 'wave_from_deg',
                    'gamma', 'spreading_s')
"""Meaning of each element of the sea-state ``Float64MultiArray.data``, in order."""

SEA_STATE_REQUIRED_LENGTH = 3
"""Hs, Tp and the wave direction are required; gamma and spreading are optional."""

WAVE_DIRECTION_LIMIT_DEG = 360.0
"""A wave direction outside [-360°, 360°] is a corrupt value, not a direction to wrap."""

SPEED_LIMIT_M_S = 50.0
"""Speeds through the water beyond ±50 m/s (about 100 kn) are corrupt, not a fast ship."""

QUATERNION_NORM_TOLERANCE = 0.1
"""A pose quaternion whose norm departs from 1 by more than this is not an orientation."""

LEVEL_NAMES = {
    'OK': DiagnosticStatus.OK,
    'WARN': DiagnosticStatus.WARN,
    'ERROR': DiagnosticStatus.ERROR,
    'STALE': DiagnosticStatus.STALE,
}
"""The criterion and input levels as ``DiagnosticStatus.level`` bytes constants."""

LEVEL_ORDER = (DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR,
               DiagnosticStatus.STALE)
"""Levels from best to worst, used to find the worst level of a set of statuses."""

MOTION_TRANSLATIONS = ('surge', 'sway', 'heave')
"""Translation components x, y, z of the motion message (surge is neglected: always 0)."""

MOTION_ROTATIONS = ('roll', 'pitch', 'yaw')
"""Rotation components x, y, z of the rotation message."""

ACCELERATION_AXES = ('x', 'y', 'z')
"""Components of a point's acceleration, in the order of ``accel.linear`` x, y, z."""

BRIDGE_WRENCH_FIELDS = {
    'split_force': ('force', 'y'),
    'split_moment': ('torque', 'x'),
    'pitch_connecting_moment': ('torque', 'y'),
}
"""Where each bridge load goes in the bridge ``WrenchStamped``."""

MIDSHIP_WRENCH_FIELDS = {
    'vertical_shear_force': ('force', 'z'),
    'vertical_bending_moment': ('torque', 'y'),
}
"""Where each midship load goes in the midship ``WrenchStamped``."""


def _require_finite(value, name):
    """Return ``value`` as float, or raise ValueError naming the non-finite quantity."""
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f'{name} is {number!r}, not a finite number')
    return number


def sea_state_from_array(data):
    """
    Parse a sea-state ``Float64MultiArray.data`` into a SeaState and the wave direction.

    Parameters
    ----------
    data : sequence of float, length 3 to 5
        ``[Hs m, Tp s, wave_from_deg, gamma (optional), spreading_s (optional)]``; the wave
        direction is where the waves come from, clockwise from north (or from the bow, as
        the node's ``wave_direction_reference`` says).

    Returns
    -------
    (SeaState, float)
        The validated sea state and the wave direction [deg] in [0, 360).

    Raises
    ------
    ValueError
        Wrong length, a NaN or infinite element, or a value the sea-state validation rejects.

    """
    values = list(data)
    if not SEA_STATE_REQUIRED_LENGTH <= len(values) <= len(SEA_STATE_FIELDS):
        raise ValueError(
            f'sea state array has {len(values)} elements; expected '
            f'{SEA_STATE_REQUIRED_LENGTH} to {len(SEA_STATE_FIELDS)}: '
            f'[{", ".join(SEA_STATE_FIELDS)}]')
    numbers = [_require_finite(value, name) for value, name in zip(values, SEA_STATE_FIELDS)]
    wave_from_deg = numbers[2]
    if abs(wave_from_deg) > WAVE_DIRECTION_LIMIT_DEG:
        raise ValueError(
            f'wave_from_deg is {wave_from_deg}, outside '
            f'[-{WAVE_DIRECTION_LIMIT_DEG:g}, {WAVE_DIRECTION_LIMIT_DEG:g}]')
    options = {}
    if len(numbers) > 3:
        options['gamma'] = numbers[3]
    if len(numbers) > 4:
        options['spreading_s'] = numbers[4]
    sea_state = SeaState(significant_wave_height_m=numbers[0], peak_period_s=numbers[1],
                         **options)
    validate_sea_state(sea_state)
    return sea_state, wave_from_deg % 360.0


def speed_from_twist(twist):
    """
    Speed through the water [m/s] from a ``geometry_msgs/Twist`` (body x component).

    Raises ValueError for a non-finite or absurd (beyond ``SPEED_LIMIT_M_S``) speed.
    """
    speed_m_s = _require_finite(twist.linear.x, 'speed (twist.linear.x)')
    if abs(speed_m_s) > SPEED_LIMIT_M_S:
        raise ValueError(f'speed {speed_m_s} m/s is beyond ±{SPEED_LIMIT_M_S:g} m/s')
    return speed_m_s


def heading_deg_from_pose(pose):
    """
    Ship heading [deg] clockwise from north in [0, 360) from a ``geometry_msgs/Pose``.

    The orientation is the ENU (REP 103) quaternion of the body frame; raises ValueError
    for a non-finite component or a quaternion that is not (nearly) of unit norm.
    """
    orientation = pose.orientation
    components = [_require_finite(getattr(orientation, axis), f'orientation.{axis}')
                  for axis in 'xyzw']
    norm = math.sqrt(sum(component * component for component in components))
    if abs(norm - 1.0) > QUATERNION_NORM_TOLERANCE:
        raise ValueError(f'orientation quaternion has norm {norm:.3g}, not 1')
    return heading_deg_from_enu_yaw(yaw_from_quaternion(*components))


def navigation_from_odometry(odometry):
    """
    Speed [m/s] and heading [deg] from a ``nav_msgs/Odometry``.

    Speed through the water is ``twist.twist.linear.x`` (body frame); the heading comes
    from the ENU pose orientation. Raises ValueError with the reason for bad values.
    """
    return speed_from_twist(odometry.twist.twist), heading_deg_from_pose(odometry.pose.pose)


OUTPUT_FIELDS = {
    'translation': (Vector3Stamped, ('vector.x', 'vector.y', 'vector.z')),
    'rotation': (Vector3Stamped, ('vector.x', 'vector.y', 'vector.z')),
    'acceleration': (AccelStamped, tuple(f'accel.linear.{axis}' for axis in ACCELERATION_AXES)),
    'bridge': (WrenchStamped, tuple(f'wrench.{part}.{axis}'
                                    for part, axis in BRIDGE_WRENCH_FIELDS.values())),
    'midship': (WrenchStamped, tuple(f'wrench.{part}.{axis}'
                                     for part, axis in MIDSHIP_WRENCH_FIELDS.values())),
}
"""
Output kind -> (message type, the dotted fields its values fill, in order); every other
field stays zero. All significant amplitudes, in body axes ``frame_id``
(docs/ros_interface.md): translation [m] x surge (neglected, 0), y sway, z heave, and
rotation [rad] x roll, y pitch, z yaw, both at G; acceleration [m/s²] ``accel.linear`` at
one monitoring point (``accel.angular`` zero); bridge loads on the starboard demihull:
force.y split force [N], torque.x split moment, torque.y pitch-connecting moment [N·m];
midship: force.z vertical shear force [N], torque.y vertical bending moment [N·m].
"""


def output_values(prediction):
    """
    Return the significant values of every output message, in publication order.

    Returns a list of (kind, point, values): ``kind`` a key of ``OUTPUT_FIELDS``,
    ``point`` the monitoring point of an 'acceleration' (None otherwise), ``values`` the
    floats of the kind's fields in order: significant amplitudes [m, rad, m/s², N, N·m]
    (0 for a response the prediction does not hold, e.g. surge). The midship loads come
    last.
    """
    motions, loads = prediction.motions, prediction.loads
    outputs = [('translation', None, significant_amplitudes(motions, MOTION_TRANSLATIONS)),
               ('rotation', None, significant_amplitudes(motions, MOTION_ROTATIONS))]
    for point, components in prediction.accelerations.items():
        outputs.append(('acceleration', point,
                        significant_amplitudes(components, ACCELERATION_AXES)))
    outputs.append(('bridge', None, significant_amplitudes(loads, BRIDGE_WRENCH_FIELDS)))
    outputs.append(('midship', None, significant_amplitudes(loads, MIDSHIP_WRENCH_FIELDS)))
    return outputs


def typed_output(kind, values, stamp, frame_id, message=None):
    """
    Fill the typed message of output ``kind`` with ``values`` (``output_values``).

    ``stamp``: builtin_interfaces/Time; ``message``: one of an earlier call, refilled
    instead of a new one (a ROS message costs more to construct than to fill).
    """
    message_type, fields = OUTPUT_FIELDS[kind]
    message = message or message_type()
    message.header.stamp = stamp
    message.header.frame_id = frame_id
    assign_fields(message, fields, values)
    return message


def serialized_output(kind, frame_id):
    """
    Return the ``serialized.SerializedMessage`` of output ``kind`` in frame ``frame_id``.

    Its ``serialize(seconds, nanoseconds, values)`` gives the bytes of the message that
    ``typed_output`` fills. Raises ``serialized.SerializedLayoutError`` where the
    middleware's serialized form cannot be rewritten in place.
    """
    message_type, fields = OUTPUT_FIELDS[kind]
    template = message_type()
    template.header.frame_id = frame_id
    return SerializedMessage(template, fields)


def _key_values(pairs):
    """Return a list of ``KeyValue`` from (key, value) pairs, formatting floats with %.6g."""
    return [KeyValue(key=key, value=f'{value:.6g}' if isinstance(value, float) else str(value))
            for key, value in pairs]


def criterion_status(check, prefix, hardware_id='', note=''):
    """
    One ``DiagnosticStatus`` for a ``CriterionCheck`` (value, limit, ratio, unit).

    The level is the check's OK/WARN/ERROR; ``note`` is appended to the message (for
    example 'holding last good prediction').
    """
    status = DiagnosticStatus(
        level=LEVEL_NAMES[check.level],
        name=f'{prefix}criterion {check.name}',
        hardware_id=hardware_id,
    )
    message = (f'{check.level}: {check.description} {check.value:.4g} {check.unit} '
               f'(limit {check.limit:.4g}, ratio {check.ratio:.2f})')
    status.message = f'{message}; {note}' if note else message
    status.values = _key_values((
        ('value', float(check.value)), ('limit', float(check.limit)),
        ('ratio', float(check.ratio)), ('unit', check.unit),
    ))
    return status


def criterion_statuses(checks, prefix, hardware_id='', note='', stale=False):
    """Return one ``DiagnosticStatus`` per criterion check; level STALE when ``stale``."""
    statuses = [criterion_status(check, prefix, hardware_id, note) for check in checks]
    if stale:
        for status in statuses:
            status.level = DiagnosticStatus.STALE
    return statuses


def input_status(name, level, message, prefix, hardware_id='', values=()):
    """
    One ``DiagnosticStatus`` for an input (sea_state, navigation, database).

    ``level`` is 'OK', 'WARN', 'ERROR' or 'STALE'; ``values`` are (key, value) pairs.
    """
    return DiagnosticStatus(level=LEVEL_NAMES[level], name=f'{prefix}input {name}',
                            message=message, hardware_id=hardware_id,
                            values=_key_values(values))


def diagnostic_array(statuses, stamp):
    """Wrap ``statuses`` in a stamped ``DiagnosticArray``."""
    array = DiagnosticArray(status=list(statuses))
    array.header.stamp = stamp
    return array


def worst_level(statuses):
    """Return the worst ``DiagnosticStatus.level`` of ``statuses`` (OK for none)."""
    return max((status.level for status in statuses), key=LEVEL_ORDER.index,
               default=DiagnosticStatus.OK)
