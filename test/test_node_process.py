# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""The node ``predictor`` as a process: clean exit on SIGINT/SIGTERM, clear start-up errors."""

import json
import os
import pathlib
import signal
import subprocess
import sys
import threading

from conftest import wait_until
import pytest
from test_node_predictor import PROFILE, synthetic_database

from twinhull_ros.node.scheduling import MIDDLEWARE_TIMER_THREAD_PREFIXES
from twinhull_ros.rao.database import save_database

SOURCE_ROOT = pathlib.Path(__file__).resolve().parents[1]
"""The tree under test (put on PYTHONPATH of the child)."""

START_TIMEOUT_S = 20.0
"""Deadline for the child to import rclpy and scipy and report 'ready' [s] (CI: 2 cores)."""

EXIT_TIMEOUT_S = 10.0
"""Deadline for the child to exit [s]."""


class Child:
    """A ``python -m twinhull_ros.node.predictor_node`` process with its output collected."""

    def __init__(self, ros_arguments):
        environment = dict(os.environ)
        environment['PYTHONPATH'] = os.pathsep.join(
            [str(SOURCE_ROOT)] + [p for p in [environment.get('PYTHONPATH')] if p])
        environment.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        environment['PYTHONUNBUFFERED'] = '1'
        self.process = subprocess.Popen(
            [sys.executable, '-m', 'twinhull_ros.node.predictor_node', '--ros-args',
             *ros_arguments],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=environment)
        self.lines = []
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self):
        """Collect the child's output lines."""
        for line in self.process.stdout:
            self.lines.append(line)

    @property
    def output(self):
        """Everything the child printed so far."""
        return ''.join(self.lines)

    def wait(self):
        """Wait for the exit; return the status (kill and fail on the deadline)."""
        try:
            status = self.process.wait(timeout=EXIT_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            pytest.fail(f'the node did not exit:\n{self.output}')
        self._reader.join(EXIT_TIMEOUT_S)
        return status


@pytest.fixture(scope='module')
def files(tmp_path_factory):
    """Write a synthetic database file and a profile file."""
    directory = tmp_path_factory.mktemp('predictor_files')
    database = directory / 'synthetic.npz'
    save_database(synthetic_database(), database)
    profile = directory / 'profile.yaml'
    profile.write_text(json.dumps(PROFILE))  # JSON is YAML
    return {'database': database, 'profile': profile, 'directory': directory}


def file_arguments(files, database=None):
    """ROS arguments selecting the test files."""
    return ['-p', f'database_path:={database or files["database"]}',
            '-p', f'profile_path:={files["profile"]}']


@pytest.mark.parametrize('executor', ['events', 'single_threaded'])
@pytest.mark.parametrize('signal_number', [signal.SIGINT, signal.SIGTERM])
def test_clean_exit_on_signal(files, signal_number, executor):
    child = Child(file_arguments(files) + ['-p', f'executor:={executor}'])
    ready = wait_until(lambda: 'ready' in child.output or child.process.poll() is not None,
                       START_TIMEOUT_S)
    assert ready and child.process.poll() is None, child.output
    child.process.send_signal(signal_number)
    assert child.wait() == 0, child.output
    assert 'Traceback' not in child.output


@pytest.mark.parametrize('content, reason', [
    (None, 'cannot use the RAO database'),
    (b'this is not a database', 'cannot use the RAO database'),
])
def test_unusable_database_is_a_clear_start_up_error(files, content, reason):
    path = files['directory'] / 'broken.npz'
    if content is None:
        path = files['directory'] / 'missing.npz'
    else:
        path.write_bytes(content)
    child = Child(file_arguments(files, database=path))
    assert child.wait() == 1, child.output
    assert reason in child.output
    assert str(path) in child.output
    assert 'Traceback' not in child.output


def test_invalid_parameter_file_is_a_clear_start_up_error(files):
    path = files['directory'] / 'bad_parameters.yaml'
    path.write_text(json.dumps(
        {'/**': {'ros__parameters': {'wave_direction_reference': 'sideways'}}}))
    child = Child(file_arguments(files) + ['--params-file', str(path)])
    assert child.wait() == 1, child.output
    assert "must be one of ('north', 'bow')" in child.output
    assert 'Traceback' not in child.output


def test_unknown_executor_is_a_clear_start_up_error(files):
    child = Child(file_arguments(files) + ['-p', 'executor:=multi'])
    assert child.wait() == 1, child.output
    assert "executor must be one of ('events', 'single_threaded')" in child.output
    assert 'Traceback' not in child.output


def middleware_timer_policies(pid):
    """Return {thread name: scheduling policy} of the Fast DDS timer threads of ``pid``."""
    policies = {}
    for entry in pathlib.Path(f'/proc/{pid}/task').iterdir():
        name = (entry / 'comm').read_text().strip()
        if name.startswith(MIDDLEWARE_TIMER_THREAD_PREFIXES):
            policies[name] = os.sched_getscheduler(int(entry.name))
    return policies


@pytest.mark.skipif(not hasattr(os, 'SCHED_BATCH'), reason='Linux scheduling policies')
@pytest.mark.parametrize('batch', [True, False])
def test_middleware_timer_threads_are_batch_scheduled(files, batch):
    """The executable puts the timer threads under SCHED_BATCH unless told not to."""
    child = Child(file_arguments(files) + ['-p', f'batch_middleware_timers:={batch}'])
    try:
        assert wait_until(lambda: 'ready' in child.output or child.process.poll() is not None,
                          START_TIMEOUT_S) and child.process.poll() is None, child.output
        if batch:
            assert wait_until(lambda: 'SCHED_BATCH for dds.ev.' in child.output, 5.0), (
                child.output)
        else:
            # main() passes the choice right after 'ready'; give it ample time
            wait_until(lambda: False, 1.0)
        policies = middleware_timer_policies(child.process.pid)
        assert policies, 'no Fast DDS timer thread found'
        expected = os.SCHED_BATCH if batch else os.SCHED_OTHER
        assert set(policies.values()) == {expected}, policies
        # the node's own thread keeps the default policy
        assert os.sched_getscheduler(child.process.pid) == os.SCHED_OTHER
    finally:
        child.process.send_signal(signal.SIGINT)
        assert child.wait() == 0, child.output
