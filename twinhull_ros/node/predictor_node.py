# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
The ROS 2 node ``predictor``: a thin adapter over ``predict.predictor.Predictor``.

Inputs (sea state, odometry or a speed) are converted by ``node.messages``; each complete,
fresh, valid set of inputs gives one prediction, published on latched topics; the health
of every input and every criterion goes to ``/diagnostics``. Nothing physical happens here.
Topics, QoS, frames and parameters are documented in ``docs/ros_interface.md``.
"""

from dataclasses import dataclass
import pathlib
import re
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import AccelStamped, TwistStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, SetParametersResult
import rclpy
from rclpy.event_handler import PublisherEventCallbacks
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.time import Time
from std_msgs.msg import Float64MultiArray

from twinhull_ros.node import messages
from twinhull_ros.node.lifecycle import (
    clean_stop, EXECUTOR_EVENTS, EXECUTOR_KINDS, EXECUTOR_SINGLE_THREADED, LATCHED_QOS,
    make_executor, shipped_file, spin_until_stopped, StopRequest)
from twinhull_ros.node.scheduling import batch_schedule_threads
from twinhull_ros.node.serialized import SerializedLayoutError
from twinhull_ros.predict.navigation import relative_wave_heading_rad
from twinhull_ros.predict.predictor import load_profile, Predictor
from twinhull_ros.rao.database import load_database

NODE_NAME = 'predictor'
"""Default node name (also the prefix of every diagnostic status name)."""

DEFAULT_DATABASE = 'config/databases/tw1.npz'
"""The shipped TW1 database, relative to the share directory or the source tree."""

DEFAULT_PROFILE = 'config/profiles/tw1.yaml'
"""The shipped TW1 predictor profile (points, air gaps, limits)."""

WAVE_DIRECTION_REFERENCES = ('north', 'bow')
"""
'north': wave_from_deg is true (clockwise from north) and the heading comes from
odometry; 'bow': wave_from_deg is clockwise from the bow and no heading is needed."""

EXIT_STARTUP_FAILURE = 1
"""Exit status when the node cannot start (bad parameter, unusable database or profile)."""

NANOSECONDS_PER_SECOND = 10 ** 9

USE_SIM_TIME = 'use_sim_time'
"""The parameter (declared by rclpy's TimeSource) that switches the node's clock to /clock."""

INPUT_NAMES = ('sea_state', 'navigation', 'database')
"""The inputs that get a status of their own, first in every DiagnosticArray."""

HOLDING_NOTE = 'holding last good prediction'
"""Appended to diagnostics while the published prediction is not from the latest inputs."""

INPUT_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                       reliability=ReliabilityPolicy.BEST_EFFORT,
                       durability=DurabilityPolicy.VOLATILE)
"""
Navigation inputs: sensor-style; only the newest sample matters, and best effort accepts
both reliable and best-effort publishers."""

SEA_STATE_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                           reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.VOLATILE)
"""Sea state: rare samples (one per wave record) that must not be lost; newest only."""

TOPIC_TOKEN = re.compile(r'[^A-Za-z0-9_]')
"""Characters not allowed in a ROS topic name token (replaced by '_')."""

STARTUP_ERRORS = (OSError, ValueError, InvalidParameterTypeException,
                  InvalidParameterValueException)
"""What a bad parameter, database or profile raises at start-up (a clear exit, no trace)."""

OUTPUT_EVENT_CALLBACKS = PublisherEventCallbacks(use_default_callbacks=False)
"""No QoS event handlers on the outputs (see ``PredictorNode._output_publisher``)."""

PREDICTION_ERRORS = (ArithmeticError, ValueError, KeyError, IndexError)
"""Numerical failures that must not stop the node (the predictor should return a status)."""


class PredictorStartupError(ValueError):
    """The node cannot start: the message says which file or parameter and why."""


@dataclass
class _Input:
    """The latest state of one input: a good value and when, or the last error."""

    value: object = None
    received_s: float = None
    error: str = ''

    def age_s(self, now_s):
        """Seconds since the last good value (inf before the first)."""
        return float('inf') if self.received_s is None else now_s - self.received_s


def _descriptor(description, floating_range=None, read_only=False):
    """Return a ParameterDescriptor with a description and an optional (min, max) range."""
    descriptor = ParameterDescriptor(description=description, read_only=read_only)
    if floating_range is not None:
        descriptor.floating_point_range = [
            FloatingPointRange(from_value=floating_range[0], to_value=floating_range[1])]
    return descriptor


PARAMETERS = {
    'database_path': ('', _descriptor(
        'RAO database file (.npz); empty = the shipped TW1 database', read_only=True)),
    'profile_path': ('', _descriptor(
        'predictor profile YAML (points, air gaps, limits); empty = the shipped TW1 profile',
        read_only=True)),
    'frame_id': ('base_link', _descriptor(
        'body frame of every output (x forward, y port, z up; REP 103)')),
    'input_timeout_s': (2.0, _descriptor(
        'navigation (odometry/speed) older than this [s] is STALE', (0.05, 3600.0))),
    'sea_state_timeout_s': (1800.0, _descriptor(
        'a sea state older than this [s] is STALE', (0.05, 86400.0))),
    'publish_rate_hz': (1.0, _descriptor(
        'rate [Hz] of the /diagnostics update and staleness check', (0.1, 50.0))),
    'max_output_rate_hz': (1.0, _descriptor(
        'highest rate [Hz] of predictions; inputs arriving faster are merged (the newest '
        'is used, at most 1/rate late); 0 = predict and publish on every input',
        (0.0, 100.0))),
    'sternway_tolerance_m_s': (0.1, _descriptor(
        'speeds down to minus this [m/s] (a ship at rest whose log reads a little '
        'sternway) are predicted at zero speed; below it the speed is outside the database',
        (0.0, 2.0))),
    'wave_direction_reference': ('north', _descriptor(
        "wave_from_deg reference: 'north' (true; heading from odometry) or 'bow' "
        '(clockwise from the bow; for speed-only TwistStamped users)')),
    'executor': (EXECUTOR_EVENTS, _descriptor(
        "executor of the predictor executable: 'events' (rclpy.experimental."
        "EventsExecutor, the cheapest wake-ups; falls back to 'single_threaded' with a "
        "warning where it is unavailable) or 'single_threaded' (SingleThreadedExecutor)",
        read_only=True)),
    'batch_middleware_timers': (True, _descriptor(
        "predictor executable: run the middleware's timed-event threads (Fast DDS "
        "'dds.ev.*') under SCHED_BATCH, so that the timer every publication restarts no "
        'longer preempts the publishing thread (Linux; node/scheduling.py)',
        read_only=True)),
}
"""Every parameter: name -> (default, descriptor)."""


def _validate_parameter(parameter):
    """Return the reason why ``parameter`` is invalid, or '' (ranges are checked by rclpy)."""
    if parameter.name == 'wave_direction_reference' and (
            parameter.value not in WAVE_DIRECTION_REFERENCES):
        return (f'wave_direction_reference must be one of {WAVE_DIRECTION_REFERENCES}, '
                f'not {parameter.value!r}')
    if parameter.name == 'executor' and parameter.value not in EXECUTOR_KINDS:
        return f'executor must be one of {EXECUTOR_KINDS}, not {parameter.value!r}'
    if parameter.name == 'frame_id' and not str(parameter.value).strip():
        return 'frame_id must not be empty'
    return ''


class PredictorNode(Node):
    """
    Predicted motions, accelerations, loads and warnings from sea state and navigation.

    Parameters
    ----------
    predictor : Predictor, optional
        Use this predictor instead of loading ``database_path`` and ``profile_path``
        (tests and embedding); the paths are then only reported.
    **node_options
        Passed to ``rclpy.node.Node`` (context, parameter_overrides, namespace, ...).

    Raises
    ------
    PredictorStartupError
        The database or profile cannot be used.
    rclpy.exceptions.InvalidParameterValueException
        A parameter value is out of range or invalid (the reason is in the message).

    """

    def __init__(self, predictor=None, node_name=NODE_NAME, **node_options):
        super().__init__(node_name, **node_options)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        for name, (default, descriptor) in PARAMETERS.items():
            self.declare_parameter(name, default, descriptor)
        # the values read on every input, kept current by _after_set_parameters
        self._parameter_values = {name: self.get_parameter(name).value for name in PARAMETERS}
        self._status_prefix = f'{self.get_name()}: '
        self._database_path = self._resolved_path('database_path', DEFAULT_DATABASE)
        self._profile_path = self._resolved_path('profile_path', DEFAULT_PROFILE)
        if predictor is None:
            predictor = self._load_predictor()
        else:
            self._database_path = 'given by the caller'
        self._predictor = predictor
        self._database_summary = self._describe_database()

        self._sea_state = _Input()
        self._navigation = _Input()
        self._last_prediction = None
        self._last_prediction_s = None
        self._prediction_error = ''
        self._published_levels = None

        self._output_publishers = {
            'translation': self._output_publisher(
                Vector3Stamped, 'prediction/motion/translation'),
            'rotation': self._output_publisher(Vector3Stamped, 'prediction/motion/rotation'),
            'bridge': self._output_publisher(WrenchStamped, 'prediction/load/bridge'),
            'midship': self._output_publisher(WrenchStamped, 'prediction/load/midship'),
        }
        self._acceleration_publishers = {}
        self._output_messages = {}
        self._serialized_outputs = {}
        self._prepare_outputs()
        self._sim_time = self.get_parameter(USE_SIM_TIME).value
        self._diagnostics_publisher = self._output_publisher(DiagnosticArray, '/diagnostics')
        self.create_subscription(Float64MultiArray, 'sea_state', self._on_sea_state,
                                 SEA_STATE_QOS)
        self.create_subscription(Odometry, 'odom', self._on_odometry, INPUT_QOS)
        self.create_subscription(TwistStamped, 'speed', self._on_speed, INPUT_QOS)
        self._timer = self.create_timer(1.0 / self._parameter('publish_rate_hz'),
                                        self._on_timer)
        self._last_update_s = None
        self._update_pending = False
        self._output_timer = None
        self._start_output_timer()
        self.add_post_set_parameters_callback(self._after_set_parameters)
        self.get_logger().info(f'ready: {self._database_summary}')
        self._publish_diagnostics()

    # parameters ------------------------------------------------------------------------

    def _output_publisher(self, message_type, topic):
        """
        Create a latched output publisher without QoS event handlers.

        Every event handler is one more entity in each executor wait set, rebuilt on every
        input message: with ten outputs the default handlers are most of the node's CPU at
        10 Hz navigation (bench/bench_node_latency.py). A QoS mismatch is still reported by
        the subscriber's own handler (``ros2 topic echo``, the monitor).
        """
        return self.create_publisher(message_type, topic, LATCHED_QOS,
                                     event_callbacks=OUTPUT_EVENT_CALLBACKS)

    def _parameter(self, name):
        """Return the current value of parameter ``name`` (without rclpy's lookup)."""
        return self._parameter_values[name]

    def _on_set_parameters(self, parameters):
        """Reject invalid values with a reason (at declaration and on set_parameters)."""
        for parameter in parameters:
            reason = _validate_parameter(parameter)
            if reason:
                return SetParametersResult(successful=False, reason=reason)
        return SetParametersResult(successful=True)

    def _after_set_parameters(self, parameters):
        """Keep the accepted values; apply changes that need more (the timer rates)."""
        for parameter in parameters:
            if parameter.name in self._parameter_values:
                self._parameter_values[parameter.name] = parameter.value
        names = {parameter.name for parameter in parameters}
        if USE_SIM_TIME in names:
            self._sim_time = self.get_parameter(USE_SIM_TIME).value
        if 'frame_id' in names:
            self._serialized_outputs.clear()
            self._output_messages.clear()
            self._prepare_outputs()
        if 'publish_rate_hz' in names:
            self.destroy_timer(self._timer)
            self._timer = self.create_timer(1.0 / self._parameter('publish_rate_hz'),
                                            self._on_timer)
        if 'max_output_rate_hz' in names:
            self._start_output_timer()

    def _start_output_timer(self):
        """(Re)create the timer that publishes merged inputs (none without a limit)."""
        if self._output_timer is not None:
            self.destroy_timer(self._output_timer)
            self._output_timer = None
        rate_hz = self._parameter('max_output_rate_hz')
        if rate_hz > 0.0:
            self._output_timer = self.create_timer(1.0 / rate_hz, self._on_output_timer)

    def _on_output_timer(self):
        """Predict from inputs that arrived while the rate limit held them back."""
        if self._update_pending:
            self._update()

    def _resolved_path(self, name, default_relative):
        """Return the file named by parameter ``name``, or the shipped default when empty."""
        value = self._parameter(name)
        return pathlib.Path(value).expanduser() if value else shipped_file(default_relative)

    def _load_predictor(self):
        """Load the database and the profile; PredictorStartupError with the reason."""
        try:
            database = load_database(str(self._database_path))
        except (OSError, ValueError) as error:
            raise PredictorStartupError(
                f'cannot use the RAO database {str(self._database_path)!r}: {error}') from None
        try:
            profile = load_profile(str(self._profile_path))
        except (OSError, ValueError) as error:
            raise PredictorStartupError(
                f'cannot use the predictor profile {str(self._profile_path)!r}: {error}'
            ) from None
        try:
            predictor = Predictor(database, profile)
        except (ValueError, KeyError) as error:
            raise PredictorStartupError(
                f'the profile {str(self._profile_path)!r} does not fit the database '
                f'{str(self._database_path)!r}: {error}') from None
        self._vessel_name = str(database.metadata.get('vessel', {}).get('name', ''))
        return predictor

    def _describe_database(self):
        """Return one line about the database in use (vessel, speed range)."""
        vessel = getattr(self, '_vessel_name', '') or self._predictor.profile.name
        low, high = self._predictor.speed_range_m_s
        self._hardware_id = vessel
        return (f'vessel {vessel}, database {self._database_path}, '
                f'profile {self._predictor.profile.source or self._profile_path}, '
                f'speeds {low:g} to {high:g} m/s')

    # inputs ----------------------------------------------------------------------------

    def _on_sea_state(self, message):
        """Parse a sea state; on error keep the last good prediction and say why."""
        try:
            value = messages.sea_state_from_array(message.data)
        except ValueError as error:
            self._reject(self._sea_state, f'invalid sea state: {error}')
            return
        self._accept(self._sea_state, value)

    def _on_odometry(self, message):
        """Take speed and heading from odometry."""
        try:
            value = messages.navigation_from_odometry(message)
        except ValueError as error:
            self._reject(self._navigation, f'invalid odometry: {error}')
            return
        self._accept(self._navigation, value)

    def _on_speed(self, message):
        """Take the speed from a TwistStamped (heading only needed for 'north')."""
        try:
            value = (messages.speed_from_twist(message.twist), None)
        except ValueError as error:
            self._reject(self._navigation, f'invalid speed: {error}')
            return
        self._accept(self._navigation, value)

    def _accept(self, state, value):
        """Store a good input value and update the prediction."""
        state.value, state.received_s, state.error = value, time.monotonic(), ''
        self._update()

    def _reject(self, state, reason):
        """Record an invalid input, warn (throttled) and report it at once."""
        state.error = reason
        self.get_logger().warning(reason, throttle_duration_sec=5.0)
        self._publish_diagnostics(only_if_changed=True)

    # prediction ------------------------------------------------------------------------

    def _inputs_ready(self, now_s):
        """Whether every input is present, valid and fresh."""
        return self._ready_beta_rad(now_s) is not None

    def _ready_beta_rad(self, now_s):
        """β [rad] when every input is present, valid and fresh, else None."""
        if (self._sea_state.error or self._navigation.error
                or self._sea_state.age_s(now_s) > self._parameter('sea_state_timeout_s')
                or self._navigation.age_s(now_s) > self._parameter('input_timeout_s')):
            return None
        return self._beta_rad()

    def _beta_rad(self):
        """Relative wave heading β [rad] from the inputs, or None without a heading."""
        _, wave_from_deg = self._sea_state.value
        _, heading_deg = self._navigation.value
        if self._parameter('wave_direction_reference') == 'bow':
            heading_deg = 0.0
        if heading_deg is None:
            return None
        return relative_wave_heading_rad(wave_from_deg, heading_deg)

    def _rate_limited(self, now_s):
        """Whether an update now would exceed ``max_output_rate_hz`` (then it waits)."""
        rate_hz = self._parameter('max_output_rate_hz')
        if rate_hz > 0.0 and self._last_update_s is not None and (
                now_s - self._last_update_s < 1.0 / rate_hz):
            self._update_pending = True
            return True
        self._update_pending = False
        self._last_update_s = now_s
        return False

    def _update(self):
        """Predict from the current inputs when they are complete; publish the outcome."""
        now_s = time.monotonic()
        beta_rad = self._ready_beta_rad(now_s)
        if beta_rad is None:
            self._update_pending = False
            self._publish_diagnostics(only_if_changed=True)
            return
        # 10-100 Hz navigation would otherwise send every output that often: the DDS cost
        # of the seven messages, not the prediction, is what loads the CPU
        if self._rate_limited(now_s):
            return
        sea_state, _ = self._sea_state.value
        speed_m_s, _ = self._navigation.value
        if -self._parameter('sternway_tolerance_m_s') <= speed_m_s < 0.0:
            speed_m_s = 0.0
        try:
            prediction = self._predictor.predict(sea_state, speed_m_s, beta_rad)
        except PREDICTION_ERRORS as error:
            prediction = None
            self._prediction_error = f'prediction failed: {type(error).__name__}: {error}'
        if prediction is not None and not prediction.ok:
            self._prediction_error = prediction.message
        if prediction is None or not prediction.ok:
            self.get_logger().warning(self._prediction_error, throttle_duration_sec=5.0)
            self._publish_diagnostics()
            return
        self._last_prediction, self._last_prediction_s = prediction, now_s
        self._prediction_error = ''
        self._publish_prediction(prediction)
        # /diagnostics follows the timer, except that a change of any level is told at once
        fresh_levels = (DiagnosticStatus.OK,) * len(INPUT_NAMES) + tuple(
            messages.LEVEL_NAMES[level] for level in prediction.check_levels)
        if fresh_levels != self._published_levels:
            self._publish_diagnostics()

    def _prepare_outputs(self):
        """
        Create every point's publisher and every kind's serialized template now.

        Made on first use instead, they cost the first prediction after start-up (or after a
        ``frame_id`` change) a few milliseconds on its publishing path; the late subscriber
        also finds every output topic from the start.
        """
        for point in self._predictor.point_names:
            self._acceleration_publisher(point)
        for kind in messages.OUTPUT_FIELDS:
            self._serialized_writer(kind)

    def _acceleration_publisher(self, point):
        """Return the latched publisher of point ``point`` (created on first use)."""
        if point not in self._acceleration_publishers:
            topic = f'prediction/acceleration/{messages_topic_token(point)}'
            self._acceleration_publishers[point] = self._output_publisher(AccelStamped, topic)
        return self._acceleration_publishers[point]

    def _stamp_ns(self):
        """Return the time now [ns] on the node's clock (ROS time)."""
        if self._sim_time:
            return self.get_clock().now().nanoseconds
        # without sim time ROS time is the system clock; rclpy's Clock.now() builds a Time
        # object through its handle, about 50 µs on a just-woken process against 10 µs here
        return time.time_ns()

    def _publish_prediction(self, prediction):
        """Publish the output messages of one prediction, the midship loads last."""
        seconds, nanoseconds = divmod(self._stamp_ns(), NANOSECONDS_PER_SECOND)
        publishers = self._output_publishers
        for kind, point, values in messages.output_values(prediction):
            publisher = publishers[kind] if point is None else (
                self._acceleration_publisher(point))
            publisher.publish(self._output_payload(kind, point, seconds, nanoseconds, values))

    def _output_payload(self, kind, point, seconds, nanoseconds, values):
        """
        Return the message of output ``kind`` (of ``point``): bytes, or typed as fallback.

        The serialized template (``node.serialized``) is made per kind and frame id by
        ``_prepare_outputs`` (the points' accelerations share one: ``serialize`` returns a
        copy); where the middleware's form cannot be rewritten in place, the output is
        published as a typed message, refilled from one update to the next.
        """
        writer = self._serialized_writer(kind)
        if writer:
            return writer.serialize(seconds, nanoseconds, values)
        key = kind, point
        message = messages.typed_output(
            kind, values, Time(seconds=seconds, nanoseconds=nanoseconds).to_msg(),
            self._parameter('frame_id'), self._output_messages.get(key))
        self._output_messages[key] = message
        return message

    def _serialized_writer(self, kind):
        """Return the serialized template of output ``kind``, False where none can be made."""
        writer = self._serialized_outputs.get(kind)
        if writer is None:
            try:
                writer = messages.serialized_output(kind, self._parameter('frame_id'))
            except SerializedLayoutError as error:
                self.get_logger().warning(
                    f'publishing the {kind} outputs as typed messages: {error}')
                writer = False
            self._serialized_outputs[kind] = writer
        return writer

    # diagnostics -----------------------------------------------------------------------

    def _on_timer(self):
        """Periodic diagnostics (and the only place where staleness shows without input)."""
        self._publish_diagnostics()

    def _input_statuses(self, now_s):
        """Return the sea_state, navigation and database statuses."""
        prefix, hardware_id = self._status_prefix, self._hardware_id
        statuses = [
            self._one_input_status('sea_state', self._sea_state, now_s,
                                   self._parameter('sea_state_timeout_s'),
                                   self._sea_state_values()),
            self._one_input_status('navigation', self._navigation, now_s,
                                   self._parameter('input_timeout_s'),
                                   self._navigation_values()),
        ]
        if self._prediction_error:
            level, text = 'ERROR', f'{self._prediction_error}; {HOLDING_NOTE}'
        else:
            level, text = 'OK', self._database_summary
        statuses.append(messages.input_status('database', level, text, prefix, hardware_id,
                                              (('path', str(self._database_path)),)))
        return statuses

    def _one_input_status(self, name, state, now_s, timeout_s, values):
        """Status of one input: ERROR (invalid), STALE (old or missing) or OK."""
        age_s = state.age_s(now_s)
        hold = f'; {HOLDING_NOTE}' if self._last_prediction is not None else ''
        if state.error:
            level, text = 'ERROR', f'{state.error}{hold}'
        elif state.received_s is None:
            level, text = 'STALE', f'no {name} received yet'
        elif age_s > timeout_s:
            level, text = 'STALE', (f'last {name} {age_s:.1f} s old (timeout {timeout_s:g} s)'
                                    f'{hold}')
        elif name == 'navigation' and self._heading_missing():
            level, text = 'ERROR', ("no heading: wave_direction_reference is 'north' and "
                                    f'only a speed (TwistStamped) was received{hold}')
        else:
            level, text = 'OK', f'{name} {age_s:.1f} s old'
        age_text = 'never' if state.received_s is None else f'{age_s:.3f}'
        return messages.input_status(name, level, text, self._status_prefix,
                                     self._hardware_id, (('age_s', age_text),) + values)

    def _heading_missing(self):
        """Whether β needs a heading that only-speed navigation did not give."""
        return (self._navigation.value[1] is None
                and self._parameter('wave_direction_reference') == 'north')

    def _sea_state_values(self):
        """Return the (key, value) pairs of the last good sea state."""
        if self._sea_state.value is None:
            return ()
        sea_state, wave_from_deg = self._sea_state.value
        return (('significant_wave_height_m', float(sea_state.significant_wave_height_m)),
                ('peak_period_s', float(sea_state.peak_period_s)),
                ('gamma', float(sea_state.gamma)),
                ('spreading_s', 'long-crested' if sea_state.spreading_s is None
                 else float(sea_state.spreading_s)),
                ('wave_from_deg', float(wave_from_deg)))

    def _navigation_values(self):
        """Return the (key, value) pairs of the last good navigation."""
        if self._navigation.value is None:
            return ()
        speed_m_s, heading_deg = self._navigation.value
        return (('speed_m_s', float(speed_m_s)),
                ('heading_deg', 'none' if heading_deg is None else float(heading_deg)),
                ('wave_direction_reference', self._parameter('wave_direction_reference')))

    def _publish_diagnostics(self, only_if_changed=False):
        """
        Publish every input status and, once there is a prediction, every criterion.

        With ``only_if_changed``, publish only when some level differs from the last
        published array (the timer publishes the rest).
        """
        now_s = time.monotonic()
        statuses = self._input_statuses(now_s)
        if self._last_prediction is not None:
            stale = not self._inputs_ready(now_s) and not self._holding_for_error()
            note = ''
            if stale:
                note = f'inputs stale; {HOLDING_NOTE}'
            elif self._holding_for_error():
                note = HOLDING_NOTE
            statuses.extend(messages.criterion_statuses(
                self._last_prediction.checks, self._status_prefix, self._hardware_id,
                note=note, stale=stale))
        levels = tuple(status.level for status in statuses)
        if only_if_changed and levels == self._published_levels:
            return
        self._diagnostics_publisher.publish(
            messages.diagnostic_array(statuses, self.get_clock().now().to_msg()))
        self._published_levels = levels

    def _holding_for_error(self):
        """Whether the published prediction is held because an input or prediction failed."""
        return bool(self._sea_state.error or self._navigation.error or self._prediction_error)


def messages_topic_token(name):
    """Make a monitoring-point name safe as one ROS topic token."""
    token = TOPIC_TOKEN.sub('_', str(name)) or 'point'
    return token if not token[0].isdigit() else f'p_{token}'


def main(args=None):
    """Run the node until SIGINT/SIGTERM; 0 on a clean stop, 1 when it cannot start."""
    # signals set a flag the spin loop reads (lifecycle.StopRequest), rclpy's handlers off
    stop = StopRequest().install()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node = executor = None
    try:
        # a context shut down from outside while loading or publishing is a stop too
        with clean_stop():
            # the executor first: a signal during the slow start-up then finds it complete
            logger = rclpy.logging.get_logger(NODE_NAME)
            executor, kind = make_executor(EXECUTOR_EVENTS, warn=logger.warning)
            try:
                node = PredictorNode()
            except STARTUP_ERRORS as error:
                logger.fatal(f'cannot start: {error}')
                return EXIT_STARTUP_FAILURE
            if node.get_parameter('executor').value == EXECUTOR_SINGLE_THREADED != kind:
                executor.shutdown()
                executor, kind = make_executor(EXECUTOR_SINGLE_THREADED)
            if node.get_parameter('batch_middleware_timers').value:
                # the node made the participant, and with it its threads
                outcome = batch_schedule_threads()
                (logger.warning if outcome.failures else logger.info)(outcome.message)
            executor.add_node(node)
            spin_until_stopped(executor, stop)
    finally:
        # the node leaves the executor, and the executor is shut down, before anything is
        # destroyed: an EventsExecutor left to the interpreter's exit crashed it
        if executor is not None:
            if node is not None:
                executor.remove_node(node)
            executor.shutdown()
            executor = None
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
