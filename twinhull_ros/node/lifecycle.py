# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
What every executable of the package shares: shipped files, latched QoS, a clean stop, executors.

The predictor, player and monitor each stop on SIGINT/SIGTERM with exit status 0; the
exceptions that mean "stop" and the shutdown race are handled here once.
"""

import contextlib
import pathlib
import signal
import sys

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

PACKAGE_NAME = 'twinhull_ros'
"""The ament package whose share directory holds the shipped configuration."""

SOURCE_ROOT = pathlib.Path(__file__).resolve().parents[2]
"""The source tree's top directory (fallback when the package is not installed)."""

LATCHED_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
"""Outputs: a late subscriber (``ros2 topic echo``, a monitor) receives the last value."""

STOP_SIGNALS = (KeyboardInterrupt, ExternalShutdownException)
"""What a spin raises on SIGINT/SIGTERM: a clean stop."""

SHUTDOWN_RACE_ERRORS = (rclpy_implementation.RCLError,)
"""What a callback that was publishing at the instant SIGINT/SIGTERM shut the context down
raises ('context is invalid'): a clean stop too, but a failure while the context is ok."""


@contextlib.contextmanager
def clean_stop():
    """Treat SIGINT/SIGTERM, and a publish racing their shutdown, as a normal end."""
    try:
        yield
    except STOP_SIGNALS:
        pass
    except SHUTDOWN_RACE_ERRORS:
        if rclpy.ok():
            raise


EXECUTOR_EVENTS = 'events'
EXECUTOR_SINGLE_THREADED = 'single_threaded'
EXECUTOR_KINDS = (EXECUTOR_EVENTS, EXECUTOR_SINGLE_THREADED)
"""
Executors a node can spin in. 'events': ``rclpy.experimental.EventsExecutor`` (Jazzy),
whose C++ event queue wakes up for each ready entity instead of rebuilding a wait set of
every subscription, publisher event, timer and service on each wake-up as
``SingleThreadedExecutor`` does; about half the CPU per message here
(bench/bench_node_latency.py). 'single_threaded': the classic executor."""

EXECUTOR_FALLBACK_ERRORS = (ImportError, AttributeError, RuntimeError, TypeError)
"""What a missing or failing EventsExecutor raises (older rclpy, a broken build)."""


def make_executor(kind=EXECUTOR_EVENTS, context=None, warn=None):
    """
    Return (executor, kind used) for ``kind`` in ``EXECUTOR_KINDS``.

    An EventsExecutor that cannot be imported or built gives a SingleThreadedExecutor
    instead, and ``warn`` (a callable taking a message), if given, says why.
    """
    if kind not in EXECUTOR_KINDS:
        raise ValueError(f'executor must be one of {EXECUTOR_KINDS}, not {kind!r}')
    if kind == EXECUTOR_EVENTS:
        try:
            from rclpy.experimental import EventsExecutor
            return EventsExecutor(context=context), EXECUTOR_EVENTS
        except EXECUTOR_FALLBACK_ERRORS as error:
            if warn is not None:
                warn(f'EventsExecutor unavailable ({type(error).__name__}: {error}); '
                     'using SingleThreadedExecutor')
    return SingleThreadedExecutor(context=context), EXECUTOR_SINGLE_THREADED


SPIN_STEP_S = 0.5
"""
Longest wait of one ``spin_once`` in ``spin_until_stopped`` [s]: a stop request is read
between steps, so a stop takes at most this long."""

HANDLED_STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""The signals that ``StopRequest`` turns into a request."""


class StopRequest:
    """
    SIGINT/SIGTERM recorded as a flag that the spin loop reads, never raised.

    rclpy's own handlers raise KeyboardInterrupt wherever the main thread is, inside an
    EventsExecutor's C++ ``spin_once`` among others. With rclpy 7.1.6 (Jazzy) such stops
    ended in a crash at exit (SIGSEGV, or SIGABRT 'Destroying callback manager with
    callbacks remaining') in about 1 in 50 to 1 in 200 stops (test_node_process, 150-200
    stops in a row). An executable that uses this calls ``rclpy.init`` with
    ``SignalHandlerOptions.NO`` and spins with ``spin_until_stopped``.
    """

    def __init__(self):
        self.requested = False

    def install(self):
        """Handle SIGINT and SIGTERM from now on; return self."""
        for signal_number in HANDLED_STOP_SIGNALS:
            signal.signal(signal_number, self._handle)
        return self

    def _handle(self, signal_number, frame):
        """Record the request (a Python signal handler runs in the main thread)."""
        self.requested = True


def spin_until_stopped(executor, stop):
    """
    Spin ``executor`` in steps of at most ``SPIN_STEP_S`` until a stop.

    A stop: ``stop.requested`` (SIGINT/SIGTERM through ``StopRequest``) or the executor's
    context shut down. Works alike for every kind of ``EXECUTOR_KINDS`` (the Jazzy
    ``EventsExecutor.spin()`` would not return to Python to see a signal at all).
    """
    context = executor.context
    while context.ok() and not stop.requested:
        executor.spin_once(timeout_sec=SPIN_STEP_S)


def shipped_file(relative_path):
    """
    Return a shipped file of the package.

    Run from a source checkout (``package.xml`` beside the ``twinhull_ros`` folder): the
    source tree's file, so a stale installed copy never shadows it. Installed: the ament
    share directory, else ``<sys.prefix>/share/twinhull_ros`` (where pip puts data files).
    Without any existing candidate, the source-tree path (for the error message).
    """
    candidates = []
    if (SOURCE_ROOT / 'package.xml').exists():
        candidates.append(SOURCE_ROOT)
    try:
        from ament_index_python.packages import get_package_share_directory
        candidates.append(pathlib.Path(get_package_share_directory(PACKAGE_NAME)))
    except (ImportError, LookupError, OSError, ValueError):
        pass
    candidates.append(pathlib.Path(sys.prefix) / 'share' / PACKAGE_NAME)
    for base in candidates:
        if (base / relative_path).exists():
            return base / relative_path
    return SOURCE_ROOT / relative_path
