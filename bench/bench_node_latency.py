# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark of the node ``predictor``: latency against a bare rclpy echo, CPU share, memory.

1. End-to-end latency: odometry published by a driver node -> the predictor's prediction
   -> the LAST of its output messages (midship loads) received by the driver; against a
   bare echo node (odometry in, one Float64MultiArray out) measured in the same run with
   the same driver, the two taking turns round trip by round trip. Goal: median ratio
   <= 1.5. It also prints, for both, when the answer was written by its publisher and
   when it reached the driver's middleware (the message info of rmw, before the driver's
   executor takes it), and the ratio of those delivery times: the latency to the output
   messages without the consumer's own executor, which takes seven messages one by one
   when all outputs are subscribed; for the predictor also when its outputs were stamped
   (input delivery and prediction before, publications after). Between processes it also
   counts from /proc how often the predictor's main thread was preempted and how often
   its middleware timer threads woke during the run, per predictor round trip (the
   predictor idles while the echoes answer).
   a. All nodes in one process and one executor, once with SingleThreadedExecutor (the
      rclpy default) and once with EventsExecutor: predictor and echo always share the
      executor, so each ratio compares like with like.
   b. As deployed, each in its own process: the predictor with its shipped executor
      (parameter ``executor``, default EventsExecutor) against two echo processes, one
      spinning SingleThreadedExecutor (the default of ``rclpy.spin``) and one spinning
      EventsExecutor; and the predictor with ``executor: single_threaded`` against the
      same two, for comparison. The driver always spins SingleThreadedExecutor.
   Two readings, both printed. The goal as the issue states it is read against the bare
   rclpy echo as ``rclpy.spin`` runs it, SingleThreadedExecutor (the ≈ 0.4-0.5 ms round
   trip of shared/DESIGN.md), as deployed, each node in its own process. The stricter
   figure compares with an echo that uses the SAME executor as the predictor: what the
   node adds to the cheapest rclpy plumbing it runs on, which a faster executor cannot
   hide.
   The predictor runs with ``max_output_rate_hz: 0`` here (a prediction for every input).
2. CPU share of a predictor process fed 10 Hz odometry (and a 1 Hz sea state): CPU time
   of the child over the wall time, with the default ``max_output_rate_hz`` (1 Hz) and with
   a prediction for every input (0), with the shipped executor and with
   ``executor: single_threaded``. Goal <= 2 % of one core. Also the idle process.
3. Resident memory (VmRSS, VmHWM) of that process.

Run from the repository root: ``python bench/bench_node_latency.py`` (ROS discovery stays on
loopback unless ROS_AUTOMATIC_DISCOVERY_RANGE is set). It uses the shipped TW1 database
and profile; without the shipped database it builds a synthetic one of the same grid size
(80 frequencies x 24 headings x 5 speeds) and says so.
"""

import argparse
import math
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

SOURCE_ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(SOURCE_ROOT))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
os.environ.setdefault('ROS_DOMAIN_ID', str(150 + os.getpid() % 50))

from geometry_msgs.msg import WrenchStamped  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
import numpy as np  # noqa: E402
import rclpy  # noqa: E402
from rclpy.context import Context  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.qos import QoSProfile  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402
from std_msgs.msg import Float64MultiArray  # noqa: E402

from twinhull_ros.node.lifecycle import (  # noqa: E402
    EXECUTOR_EVENTS, EXECUTOR_KINDS, EXECUTOR_SINGLE_THREADED, make_executor,
    spin_until_stopped, StopRequest)
from twinhull_ros.node.player import enu_quaternion  # noqa: E402
from twinhull_ros.node.predictor_node import (  # noqa: E402
    LATCHED_QOS, PARAMETERS, PredictorNode)
from twinhull_ros.node.scheduling import MIDDLEWARE_TIMER_THREAD_PREFIXES  # noqa: E402
from twinhull_ros.predict.predictor import load_profile, Predictor  # noqa: E402
from twinhull_ros.rao import database as rao_database  # noqa: E402

SHIPPED_DATABASE = SOURCE_ROOT / 'config' / 'databases' / 'tw1.npz'
SHIPPED_PROFILE = SOURCE_ROOT / 'config' / 'profiles' / 'tw1.yaml'

SEA_STATE = [0.08, 1.6, 10.0, 3.3, 10.0]
"""A spread TW1 model-scale sea: Hs [m], Tp [s], from [deg], gamma, s."""

SPEED_M_S = 1.25
"""Fn 0.2 at TW1 model scale."""

LATENCY_GOAL_RATIO = 1.5
CPU_GOAL_PERCENT = 2.0
ODOMETRY_RATE_HZ = 10.0
WAIT_S = 5.0
WARM_UP_ROUND_TRIPS = 50


def synthetic_database_file(directory):
    """Write a synthetic database with the shipped grid size; return its path."""
    omega = np.linspace(0.63, 11.3, 80)
    heading = rao_database.uniform_heading_grid(24)
    speed = np.linspace(0.0, 2.51, 5)
    names = rao_database.REQUIRED_RESPONSES
    shape = 1.0 / (1.0 + ((omega - 5.0) / 2.0) ** 2)
    direction = 2.0 + np.cos(heading)
    rao = (np.ones((speed.size, 1, len(names), 1)) * direction[None, :, None, None]
           * shape[None, None, None, :]).astype(complex)
    metadata = rao_database.database_metadata(
        vessel={'name': 'synthetic (bench)'}, interaction_model='none', rho=1000.0,
        gravity=9.81, build_options={'synthetic': True})
    database = rao_database.RaoDatabase(omega, heading, speed, tuple(names), rao,
                                        np.array([0.0, 0.0, 0.06]), metadata)
    path = pathlib.Path(directory) / 'synthetic_tw1_grid.npz'
    rao_database.save_database(database, path)
    return path


def odometry(heading_deg, speed_m_s):
    """Return an odometry message with a compass heading (ENU yaw = 90° − heading)."""
    message = Odometry()
    orientation = message.pose.pose.orientation
    orientation.x, orientation.y, orientation.z, orientation.w = enu_quaternion(heading_deg)
    message.twist.twist.linear.x = speed_m_s
    return message


ECHO_PREFIXES = {EXECUTOR_SINGLE_THREADED: 'echo', EXECUTOR_EVENTS: 'events_echo'}
"""Topic prefix of the echo process that spins each executor."""


class Echo(Node):
    """The bare rclpy reference: odometry in, one Float64MultiArray out."""

    def __init__(self, context, prefix='echo'):
        super().__init__(prefix, context=context)
        self._publisher = self.create_publisher(Float64MultiArray, f'{prefix}_out',
                                                LATCHED_QOS)
        self.create_subscription(Odometry, f'{prefix}_in', self._on_odometry,
                                 QoSProfile(depth=1))

    def _on_odometry(self, message):
        """Republish the speed at once."""
        self._publisher.publish(Float64MultiArray(data=[message.twist.twist.linear.x]))


class Driver(Node):
    """Publishes odometry and records when the answer arrives."""

    def __init__(self, context, all_outputs, message_info=True):
        """
        Create the publishers and subscriptions; ``message_info``: read rmw's message info.

        The rclpy 7.1.6 EventsExecutor fails on callbacks that take the message info
        (SystemError 'null argument to internal routine'): a driver in one spins without.
        """
        super().__init__('driver', context=context)
        self.sea_state = self.create_publisher(Float64MultiArray, 'sea_state', 1)
        self.odom = self.create_publisher(Odometry, 'odom', 1)
        self.echoes = {prefix: self.create_publisher(Odometry, f'{prefix}_in', 1)
                       for prefix in ECHO_PREFIXES.values()}
        self.echo = self.echoes['echo']
        self.arrivals = 0
        self.first_arrival_s = None
        self.round_start_ns = 0
        self.answer = None
        arrived = self._arrived if message_info else self._arrived_without_info
        self.create_subscription(WrenchStamped, 'prediction/load/midship', arrived,
                                 LATCHED_QOS)
        for prefix in ECHO_PREFIXES.values():
            self.create_subscription(Float64MultiArray, f'{prefix}_out', arrived,
                                     LATCHED_QOS)
        if all_outputs:
            # a realistic consumer: every output subscribed (the midship loads come last)
            from geometry_msgs.msg import AccelStamped, Vector3Stamped
            for message_type, topic in (
                    (Vector3Stamped, 'prediction/motion/translation'),
                    (Vector3Stamped, 'prediction/motion/rotation'),
                    (WrenchStamped, 'prediction/load/bridge'),
                    (AccelStamped, 'prediction/acceleration/bridge'),
                    (AccelStamped, 'prediction/acceleration/laboratory'),
                    (AccelStamped, 'prediction/acceleration/working_deck')):
                self.create_subscription(message_type, topic, self._output_arrived,
                                         LATCHED_QOS)

    def _output_arrived(self, message):
        """Note when the first message of a round trip arrives (the consumer's share)."""
        header = getattr(message, 'header', None)
        if header is not None and (header.stamp.sec * 10 ** 9 + header.stamp.nanosec
                                   < self.round_start_ns):
            return  # an output of an earlier round trip, taken late
        if self.first_arrival_s is None:
            self.first_arrival_s = time.perf_counter()

    def _arrived(self, message, info):
        """
        Count an answer; keep its times [ns, system clock].

        (stamp, written, received): the predictor's header stamp (None for the echo), and
        from the middleware's message info when the publisher wrote it and when this
        process's middleware received it (before this executor took it).
        """
        self._output_arrived(message)
        header = getattr(message, 'header', None)
        stamp_ns = None if header is None else (
            header.stamp.sec * 10 ** 9 + header.stamp.nanosec)
        self.answer = (stamp_ns, info['source_timestamp'], info['received_timestamp'])
        self.arrivals += 1

    def _arrived_without_info(self, message):
        """Count an answer without the middleware's times (which are then NaN)."""
        self._arrived(message, UNKNOWN_MESSAGE_INFO)


def spin_until(executor, condition, timeout_s=WAIT_S):
    """Spin until ``condition()``; raise on the deadline."""
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError('no answer within the deadline')
        executor.spin_once(timeout_sec=0.01)


UNKNOWN_MESSAGE_INFO = {'source_timestamp': math.nan, 'received_timestamp': math.nan}
"""Message info of a driver that does not read it: its times are NaN."""

ROUND_TRIP_FIELDS = ('taken', 'first_taken', 'stamped', 'written', 'delivered')
"""What ``round_trip`` times [ms from the input's publication], in order:

taken: the answer the driver counts (the midship loads, published last, or the echo's one
message) taken by the driver's executor: the round trip. first_taken: the first message of
this round trip on any subscribed output (with all outputs subscribed the rest is the node
publishing the others and the consumer taking them). stamped: the predictor's output stamp,
taken after the prediction and before the first publication (input delivery and prediction
before it; NaN for the echo, whose answer has no header). written and delivered: from the
middleware's message info, when the answer was written by its publisher and when it reached
the driver's middleware, before the driver's executor took it: the latency to the output
messages without the consumer's own executor. The node's and the driver's clocks are the
same system clock.
"""


def round_trip(executor, driver, publisher, index):
    """One round trip through ``publisher``: the ``ROUND_TRIP_FIELDS`` times [ms]."""
    before = driver.arrivals
    message = odometry(heading_deg=float(index % 360), speed_m_s=SPEED_M_S)
    driver.first_arrival_s = None
    driver.round_start_ns = driver.get_clock().now().nanoseconds
    start = time.perf_counter()
    publisher.publish(message)
    spin_until(executor, lambda: driver.arrivals > before)
    taken_ms = (time.perf_counter() - start) * 1e3
    stamp_ns, written_ns, received_ns = driver.answer
    stamped_ms = math.nan if stamp_ns is None else (stamp_ns - driver.round_start_ns) * 1e-6
    return (taken_ms, (driver.first_arrival_s - start) * 1e3, stamped_ms,
            (written_ns - driver.round_start_ns) * 1e-6,
            (received_ns - driver.round_start_ns) * 1e-6)


def latency(database_path, profile_path, count, all_outputs, kind):
    """Measure predictor and echo round trips in one executor of ``kind``; the figures."""
    context = Context()
    rclpy.init(context=context)
    try:
        predictor = Predictor(rao_database.load_database(database_path),
                              load_profile(profile_path))
        node = PredictorNode(predictor=predictor, context=context, parameter_overrides=[
            Parameter('max_output_rate_hz', value=0.0)])
        echo = Echo(context)
        driver = Driver(context, all_outputs, message_info=kind != EXECUTOR_EVENTS)
        executor, used = make_executor(kind, context=context)
        if used != kind:
            raise RuntimeError(f'{kind} executor unavailable')
        for each in (node, echo, driver):
            executor.add_node(each)
        spin_until(executor, lambda: driver.odom.get_subscription_count() > 0
                   and driver.echo.get_subscription_count() > 0
                   and driver.sea_state.get_subscription_count() > 0)
        driver.sea_state.publish(Float64MultiArray(data=SEA_STATE))
        spin_until(executor, lambda: node._sea_state.value is not None)
        # interleaved so that machine load affects both alike
        figures = _interleaved(executor, driver, count,
                               {'predictor': driver.odom, 'echo': driver.echo})
        executor.shutdown()
        for each in (driver, echo, node):
            each.destroy_node()
        return figures
    finally:
        rclpy.shutdown(context=context)


def _child(arguments, output_rate_hz=0.0, kind=None):
    """
    Start ``python -m twinhull_ros.node.predictor_node`` or this script as an echo.

    ``kind``: the executor (``executor`` parameter of the predictor; None: its default).
    """
    environment = dict(os.environ)
    environment['PYTHONPATH'] = str(SOURCE_ROOT)
    if arguments == 'echo':
        command = [sys.executable, str(pathlib.Path(__file__).resolve()), '--echo-process',
                   kind]
    else:
        database_path, profile_path = arguments
        command = [sys.executable, '-m', 'twinhull_ros.node.predictor_node', '--ros-args',
                   '-p', f'database_path:={database_path}', '-p',
                   f'profile_path:={profile_path}', '-p',
                   f'max_output_rate_hz:={output_rate_hz:.1f}', '--log-level', 'warn']
        if kind is not None:
            command[-2:-2] = ['-p', f'executor:={kind}']
    return subprocess.Popen(command, env=environment)


def _stop(child):
    """SIGINT a child and wait for it."""
    child.send_signal(2)
    child.wait(timeout=10.0)


def run_echo_process(kind):
    """Run the Echo node alone in an executor of ``kind`` until SIGINT/SIGTERM."""
    stop = StopRequest().install()
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    node = Echo(None, ECHO_PREFIXES[kind])
    executor, used = make_executor(kind)
    if used != kind:
        raise RuntimeError(f'{kind} executor unavailable')
    executor.add_node(node)
    try:
        spin_until_stopped(executor, stop)
    finally:
        executor.remove_node(node)
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()


def latency_between_processes(database_path, profile_path, count, all_outputs, kind=None):
    """
    Measure predictor and echo round trips, each in its own process.

    The predictor spins ``kind`` (None: its default); both echo processes run.
    """
    children = [_child((database_path, profile_path), kind=kind)] + [
        _child('echo', kind=each) for each in EXECUTOR_KINDS]
    context = Context()
    rclpy.init(context=context)
    try:
        driver = Driver(context, all_outputs)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(driver)
        spin_until(executor, lambda: driver.odom.get_subscription_count() > 0
                   and all(echo.get_subscription_count() > 0
                           for echo in driver.echoes.values())
                   and driver.sea_state.get_subscription_count() > 0, 30.0)
        driver.sea_state.publish(Float64MultiArray(data=SEA_STATE))
        time.sleep(0.5)
        publishers = {'predictor': driver.odom}
        publishers.update({f'echo {each}': driver.echoes[ECHO_PREFIXES[each]]
                           for each in EXECUTOR_KINDS})
        before = _thread_switches(children[0].pid)
        figures = _interleaved(executor, driver, count, publishers)
        after = _thread_switches(children[0].pid)
        figures['predictor'].update({
            name: (after[name] - before[name]) / (count + WARM_UP_ROUND_TRIPS)
            for name in after})
        executor.shutdown()
        driver.destroy_node()
        return figures
    finally:
        rclpy.shutdown(context=context)
        for child in children:
            _stop(child)


def _interleaved(executor, driver, count, publishers):
    """
    Warm up, then ``count`` round trips through each of ``publishers`` (label -> publisher).

    The publishers take turns round trip by round trip, so that a change of the machine's
    speed during the run affects every label alike. Returns label -> {name: median [ms]}
    for each of ``ROUND_TRIP_FIELDS`` and 'taken_p90', the 90th percentile round trip.
    """
    for index in range(WARM_UP_ROUND_TRIPS):
        for publisher in publishers.values():
            round_trip(executor, driver, publisher, index)
    samples = {label: [] for label in publishers}
    for index in range(count):
        for label, publisher in publishers.items():
            samples[label].append(round_trip(executor, driver, publisher, index))
    figures = {}
    for label, trips in samples.items():
        figures[label] = {name: statistics.median(trip[index] for trip in trips)
                          for index, name in enumerate(ROUND_TRIP_FIELDS)}
        taken = sorted(trip[0] for trip in trips)
        figures[label]['taken_p90'] = taken[int(0.9 * len(taken))]
    return figures


def _process_cpu_s(pid):
    """User + system CPU time [s] of process ``pid`` from /proc."""
    fields = pathlib.Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def _thread_switches(pid):
    """
    Context switches of process ``pid`` so far, from /proc: a dict of two counts.

    'preempted': the main thread's involuntary switches (the node's callbacks and
    publications run there); 'timer_wakeups': the voluntary switches of the middleware's
    timed-event threads (Fast DDS 'dds.ev.*': one per wake-up).
    """
    counts = {'preempted': 0, 'timer_wakeups': 0}
    for task in pathlib.Path(f'/proc/{pid}/task').iterdir():
        try:
            lines = (task / 'status').read_text().splitlines()
        except OSError:
            continue  # a thread that ended meanwhile
        status = dict(line.split(':', 1) for line in lines)
        if int(task.name) == pid:
            counts['preempted'] += int(status['nonvoluntary_ctxt_switches'])
        elif status['Name'].strip().startswith(MIDDLEWARE_TIMER_THREAD_PREFIXES):
            counts['timer_wakeups'] += int(status['voluntary_ctxt_switches'])
    return counts


def _process_memory_mb(pid):
    """(VmRSS, VmHWM) [MB] of process ``pid``."""
    values = {}
    for line in pathlib.Path(f'/proc/{pid}/status').read_text().splitlines():
        key, _, value = line.partition(':')
        if key in ('VmRSS', 'VmHWM'):
            values[key] = int(value.split()[0]) / 1024.0
    return values['VmRSS'], values['VmHWM']


def cpu_and_memory(database_path, profile_path, duration_s, output_rate_hz, rate_hz,
                   kind=None):
    """
    Run a predictor process (executor ``kind``; None: its default) fed ``rate_hz`` odometry.

    ``rate_hz`` 0: no input (idle). Returns (CPU % of one core, RSS MB, peak RSS MB,
    outputs received per second).
    """
    child = _child((database_path, profile_path), output_rate_hz, kind)
    context = Context()
    rclpy.init(context=context)
    try:
        driver = Driver(context, all_outputs=True)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(driver)
        spin_until(executor, lambda: driver.odom.get_subscription_count() > 0
                   and driver.sea_state.get_subscription_count() > 0, 30.0)
        driver.sea_state.publish(Float64MultiArray(data=SEA_STATE))
        # settle (first predictions create publishers), then measure
        period_s = 1.0 / (rate_hz or ODOMETRY_RATE_HZ)
        phases = {}
        for phase, length_s in (('settle', 2.0), ('measure', duration_s)):
            start_cpu_s, start_s = _process_cpu_s(child.pid), time.monotonic()
            start_arrivals = driver.arrivals
            next_s, index = start_s, 0
            while time.monotonic() - start_s < length_s:
                if rate_hz:
                    driver.odom.publish(odometry(float(index % 360), SPEED_M_S))
                    if index % int(rate_hz) == 0:
                        driver.sea_state.publish(Float64MultiArray(data=SEA_STATE))
                index += 1
                next_s += period_s
                while time.monotonic() < next_s:
                    executor.spin_once(timeout_sec=max(0.0, next_s - time.monotonic()))
            wall_s = time.monotonic() - start_s
            phases[phase] = ((_process_cpu_s(child.pid) - start_cpu_s) / wall_s,
                             (driver.arrivals - start_arrivals) / wall_s)
        rss_mb, peak_mb = _process_memory_mb(child.pid)
        executor.shutdown()
        driver.destroy_node()
        return 100.0 * phases['measure'][0], rss_mb, peak_mb, phases['measure'][1]
    finally:
        rclpy.shutdown(context=context)
        _stop(child)


def main():
    """Print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('--count', type=int, default=1000, help='round trips per kind')
    parser.add_argument('--cpu-seconds', type=float, default=10.0)
    parser.add_argument('--database', default=None)
    parser.add_argument('--profile', default=str(SHIPPED_PROFILE))
    parser.add_argument('--echo-process', choices=EXECUTOR_KINDS, help=argparse.SUPPRESS)
    arguments = parser.parse_args()
    if arguments.echo_process:
        run_echo_process(arguments.echo_process)
        return
    with tempfile.TemporaryDirectory() as directory:
        database = arguments.database
        if database is None:
            if SHIPPED_DATABASE.exists():
                database = str(SHIPPED_DATABASE)
            else:
                database = str(synthetic_database_file(directory))
                print('note: no shipped config/databases/tw1.npz yet; using a synthetic '
                      'database of the same grid size (80 x 24 x 5)')
        print(f'database {database}\nprofile  {arguments.profile}')
        print(f'sea state {SEA_STATE} (Hs, Tp, from, gamma, s), speed {SPEED_M_S} m/s')
        shipped_kind = PARAMETERS['executor'][0]
        for all_outputs in (False, True):
            label = 'all 7 outputs subscribed' if all_outputs else 'midship loads only'
            for kind in EXECUTOR_KINDS:
                figures = latency(database, arguments.profile, arguments.count, all_outputs,
                                  kind)
                _print_latency(f'one executor ({kind}), {label}', arguments.count, figures,
                               figures['echo'], 'echo in the same executor')
            for kind in (shipped_kind, EXECUTOR_SINGLE_THREADED):
                figures = latency_between_processes(database, arguments.profile,
                                                    arguments.count, all_outputs, kind)
                where = f'separate processes, predictor {kind}'
                _print_latency(f'{where}, {label}', arguments.count, figures,
                               figures[f'echo {EXECUTOR_SINGLE_THREADED}'],
                               f'echo process {EXECUTOR_SINGLE_THREADED} (rclpy.spin: '
                               'the goal)')
                if kind != EXECUTOR_SINGLE_THREADED:
                    _print_latency(f'{where}, {label}', arguments.count, figures,
                                   figures[f'echo {kind}'],
                                   f'echo process {kind} (same executor: stricter)')
        shipped_rate_hz = PARAMETERS['max_output_rate_hz'][0]
        for label, output_rate_hz, rate_hz in (
                ('idle (no input)', shipped_rate_hz, 0.0),
                (f'{ODOMETRY_RATE_HZ:g} Hz odometry + 1 Hz sea state, default '
                 f'max_output_rate_hz {shipped_rate_hz:g}', shipped_rate_hz, ODOMETRY_RATE_HZ),
                (f'{ODOMETRY_RATE_HZ:g} Hz odometry + 1 Hz sea state, a prediction per '
                 'input (max_output_rate_hz 0)', 0.0, ODOMETRY_RATE_HZ)):
            for kind in (shipped_kind, EXECUTOR_SINGLE_THREADED):
                cpu_percent, rss_mb, peak_mb, outputs_hz = cpu_and_memory(
                    database, arguments.profile, arguments.cpu_seconds, output_rate_hz,
                    rate_hz, kind)
                print(f'CPU {label}, executor {kind} ({arguments.cpu_seconds:g} s): '
                      f'{cpu_percent:.2f} % of one core (goal <= {CPU_GOAL_PERCENT} %); '
                      f'predictions received {outputs_hz:.1f}/s; resident memory '
                      f'{rss_mb:.1f} MB (peak {peak_mb:.1f} MB)')


def _print_latency(where, count, figures, echo, reference):
    """Print the predictor's and one echo's round trips and their ratios."""
    predictor = figures['predictor']
    delivery = not math.isnan(predictor['delivered'])
    written = (f', last written after {predictor["written"]:.3f}, delivered after '
               f'{predictor["delivered"]:.3f}') if delivery else ''
    echo_written = (f'; written after {echo["written"]:.3f}, delivered after '
                    f'{echo["delivered"]:.3f}') if delivery else ''
    delivered_ratio = (f', delivered {predictor["delivered"] / echo["delivered"]:.2f}'
                       if delivery else '')
    switches = (f'; per round trip its thread preempted {predictor["preempted"]:.1f} times, '
                f'its timer threads woken {predictor["timer_wakeups"]:.1f}'
                if 'preempted' in predictor else '')
    print(f'latency ({where}, {count} each): predictor median {predictor["taken"]:.3f} ms '
          f'(p90 {predictor["taken_p90"]:.3f}; outputs stamped after '
          f'{predictor["stamped"]:.3f}{written}, first output taken after '
          f'{predictor["first_taken"]:.3f}{switches}), {reference} median {echo["taken"]:.3f} ms '
          f'(p90 {echo["taken_p90"]:.3f}{echo_written}); ratio '
          f'{predictor["taken"] / echo["taken"]:.2f}{delivered_ratio} (goal <= '
          f'{LATENCY_GOAL_RATIO})')


if __name__ == '__main__':
    main()
