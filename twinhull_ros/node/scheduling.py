# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Scheduling policy of the middleware's own threads in the node's process (Linux).

Each publication to a reliable subscriber restarts a per-reader timer of Fast DDS (its
NACK-suppression event, ``ReaderProxy::from_unsent_to_status``), which wakes the
participant's timed-event thread (named ``dds.ev.<participant>``). Under the default
policy the woken thread, having slept, preempts the thread that publishes at once: with
the seven outputs subscribed, 11-35 preemptions of the node's thread per prediction in the
latency bench (3-6 under ``SCHED_BATCH``), and twice the time to write them
(docs/ros_interface.md, Performance). Under ``SCHED_BATCH``
a woken thread does not preempt a running one (Linux's fair scheduler), so that the timer
work runs when the publishing thread next sleeps, a fraction of a millisecond later; the
timers themselves (heartbeats every seconds, NACK responses after milliseconds) keep their
times on an idle core.

Failure is an outcome, not an exception: a platform without ``SCHED_BATCH``, a process
with no such thread (another middleware) or a refused change leaves the threads as they
were and says why.
"""

import dataclasses
import os
import pathlib

MIDDLEWARE_TIMER_THREAD_PREFIXES = ('dds.ev.',)
"""Name prefixes of the middleware's timed-event threads: Fast DDS 2.14, one per participant."""

TASK_DIRECTORY = pathlib.Path('/proc/self/task')
"""Where Linux lists the threads of this process (one directory per thread id)."""


@dataclasses.dataclass(frozen=True)
class SchedulingOutcome:
    """
    What ``batch_schedule_threads`` did.

    Attributes
    ----------
    threads : tuple of str
        Names of the threads now scheduled ``SCHED_BATCH``.
    failures : tuple of str
        One reason per thread (or for all) left as it was.

    """

    threads: tuple = ()
    failures: tuple = ()

    @property
    def message(self):
        """One line for the log."""
        done = (f'SCHED_BATCH for {", ".join(self.threads)}' if self.threads
                else 'no middleware timer thread rescheduled')
        return done + ''.join(f'; {failure}' for failure in self.failures)


def _thread_names(task_directory):
    """Return [(thread id, name)] of the threads listed in ``task_directory``."""
    threads = []
    for entry in sorted(task_directory.iterdir()):
        try:
            threads.append((int(entry.name), (entry / 'comm').read_text().strip()))
        except (OSError, ValueError):
            continue  # a thread that ended meanwhile, or not a thread's entry
    return threads


def batch_schedule_threads(prefixes=MIDDLEWARE_TIMER_THREAD_PREFIXES,
                           task_directory=TASK_DIRECTORY):
    """
    Schedule this process's threads whose names start with ``prefixes`` ``SCHED_BATCH``.

    Parameters
    ----------
    prefixes : tuple of str
        Thread name prefixes (Linux ``comm``, at most 15 characters).
    task_directory : pathlib.Path
        The process's thread list, ``/proc/self/task``.

    Returns
    -------
    SchedulingOutcome
        Never raises for a missing platform feature, thread or permission.

    """
    if not hasattr(os, 'SCHED_BATCH') or not hasattr(os, 'sched_setscheduler'):
        return SchedulingOutcome(failures=('SCHED_BATCH is not available here',))
    try:
        threads = _thread_names(pathlib.Path(task_directory))
    except OSError as error:
        return SchedulingOutcome(failures=(f'cannot list the threads: {error}',))
    done, failures = [], []
    for thread_id, name in threads:
        if not name.startswith(tuple(prefixes)):
            continue
        try:
            # the priority of SCHED_BATCH must be 0; the nice value is kept
            os.sched_setscheduler(thread_id, os.SCHED_BATCH, os.sched_param(0))
        except OSError as error:
            failures.append(f'{name}: {error.strerror or error}')
            continue
        done.append(name)
    return SchedulingOutcome(tuple(done), tuple(failures))
