# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""Scheduling of the middleware's timer threads (node/scheduling.py)."""

import os

import pytest
import rclpy
from rclpy.node import Node

from twinhull_ros.node.scheduling import (
    batch_schedule_threads, MIDDLEWARE_TIMER_THREAD_PREFIXES, SchedulingOutcome,
    TASK_DIRECTORY)

LINUX_POLICIES = pytest.mark.skipif(not hasattr(os, 'SCHED_BATCH'),
                                    reason='Linux scheduling policies')

UNUSED_THREAD_ID = 2 ** 22 + 1
"""Above Linux's largest pid_max (2**22): no thread has this id."""


def thread_policies(prefixes):
    """Return {thread id: policy} of this process's threads named with ``prefixes``."""
    policies = {}
    for entry in TASK_DIRECTORY.iterdir():
        if (entry / 'comm').read_text().strip().startswith(prefixes):
            policies[int(entry.name)] = os.sched_getscheduler(int(entry.name))
    return policies


@LINUX_POLICIES
def test_the_participant_timer_thread_is_batch_scheduled(ros_context):
    node = Node('scheduling_probe', context=ros_context)  # the participant and its threads
    try:
        if rclpy.get_rmw_implementation_identifier() != 'rmw_fastrtps_cpp':
            pytest.skip('the timer thread names are those of Fast DDS')
        before = thread_policies(MIDDLEWARE_TIMER_THREAD_PREFIXES)
        assert before, 'Fast DDS runs no timed-event thread?'
        outcome = batch_schedule_threads()
        assert outcome.failures == ()
        assert len(outcome.threads) == len(before)
        assert all(name.startswith('dds.ev.') for name in outcome.threads)
        assert set(thread_policies(MIDDLEWARE_TIMER_THREAD_PREFIXES).values()) == {
            os.SCHED_BATCH}
        assert 'SCHED_BATCH for dds.ev.' in outcome.message
        # only those: this (the main) thread keeps its policy
        assert os.sched_getscheduler(0) == os.SCHED_OTHER
    finally:
        node.destroy_node()


def fake_task_directory(root, threads):
    """Write a /proc/<pid>/task look-alike: {entry name: thread name}."""
    for entry, name in threads.items():
        (root / entry).mkdir()
        if name is not None:
            (root / entry / 'comm').write_text(name + '\n')
    return root


@LINUX_POLICIES
def test_a_refused_change_is_reported_not_raised(tmp_path):
    directory = fake_task_directory(tmp_path, {
        str(UNUSED_THREAD_ID): 'dds.ev.0', str(UNUSED_THREAD_ID + 1): 'python',
        'not_a_thread': 'dds.ev.1', str(UNUSED_THREAD_ID + 2): None})
    outcome = batch_schedule_threads(task_directory=directory)
    assert outcome.threads == ()
    assert len(outcome.failures) == 1 and outcome.failures[0].startswith('dds.ev.0: ')
    assert 'no middleware timer thread rescheduled' in outcome.message


def test_no_thread_list_is_reported_not_raised(tmp_path):
    outcome = batch_schedule_threads(task_directory=tmp_path / 'missing')
    assert outcome.threads == () and len(outcome.failures) == 1
    assert outcome.failures[0].startswith(('cannot list the threads',
                                           'SCHED_BATCH is not available'))


def test_no_matching_thread_changes_nothing(tmp_path):
    directory = fake_task_directory(tmp_path, {str(UNUSED_THREAD_ID): 'python'})
    assert batch_schedule_threads(task_directory=directory) in (
        SchedulingOutcome(), SchedulingOutcome(failures=('SCHED_BATCH is not available here',)))
