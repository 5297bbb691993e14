# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark one prediction update (``Predictor.predict``) for the TW1 database.

Uses the shipped ``config/databases/tw1.npz`` with ``config/profiles/tw1.yaml``; when the
database has not been built yet, a synthetic database on the same grids as the shipped
build (60 wave frequencies, 24 headings over the full circle, 5 speeds) stands in, and the
output says so. Goal: median ≤ 0.1 ms for a spread sea. Prints median and percentiles of
the wall time of single calls (time.perf_counter), for a spread and a long-crested sea,
with speed and heading varied from call to call as odometry does (the sea state, which
changes once per wave record, kept), and with a new sea state on every call. Each timed
update includes reading the criterion levels (evaluated on first read, as the node does).

Run: ``python bench/bench_predictor.py [--calls N] [--database PATH] [--profile PATH]``.
"""

import argparse
import dataclasses
import math
import os
from pathlib import Path
import sys
import time

import numpy as np

PROJECT_ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(PROJECT_ROOT))

from twinhull_ros.predict.predictor import load_profile, Predictor  # noqa: E402
from twinhull_ros.rao.database import LOAD_NAMES, MOTION_NAMES, RaoDatabase  # noqa: E402
from twinhull_ros.seastate.spectra import SeaState  # noqa: E402

DEFAULT_DATABASE = PROJECT_ROOT / 'config' / 'databases' / 'tw1.npz'
DEFAULT_PROFILE = PROJECT_ROOT / 'config' / 'profiles' / 'tw1.yaml'
GOAL_MEDIAN_MS = 0.1
"""Goal of the brief for the median of one update in a spread sea [ms]."""

SYNTHETIC_FREQUENCIES = 60
SYNTHETIC_HEADINGS = 24
SYNTHETIC_FROUDE_NUMBERS = (0.0, 0.1, 0.2, 0.3, 0.4)
TW1_LENGTH_M = 4.0
GRAVITY_M_S2 = 9.81
MODEL_SPEED_LIMIT_M_S = 5.0
"""Databases slower than this are model scale (TW1: Fn 0.4 is 2.5 m/s)."""


def synthetic_database():
    """Return a TW1-sized database with smooth complex RAOs (timing only, not physics)."""
    omega = np.linspace(1.5, 12.0, SYNTHETIC_FREQUENCIES)
    heading = 2.0 * math.pi * np.arange(SYNTHETIC_HEADINGS) / SYNTHETIC_HEADINGS
    speed = np.array(SYNTHETIC_FROUDE_NUMBERS) * math.sqrt(GRAVITY_M_S2 * TW1_LENGTH_M)
    names = MOTION_NAMES + LOAD_NAMES
    beta = heading[None, :, None, None]
    scale = np.linspace(0.2, 1.0, len(names))[None, None, :, None]
    resonance = 1.0 / (1.0 - (omega / 5.0) ** 2 + 0.4j * omega / 5.0)
    rao = scale * (np.cos(beta) + 1j * np.sin(beta)) * resonance[None, None, None, :]
    rao = np.broadcast_to(rao, (speed.size, heading.size, len(names), omega.size)).copy()
    rao[:, :, len(MOTION_NAMES):, :] *= 1e3
    return RaoDatabase(wave_frequency=omega, heading=heading, speed=speed,
                       response_names=names, rao=rao,
                       centre_of_gravity=np.array([0.0, 0.0, 0.06]),
                       metadata={'gravity': GRAVITY_M_S2})


def load_or_make_database(path):
    """Return (database, description)."""
    if path.exists():
        from twinhull_ros.rao.database import load_database

        return load_database(path), str(path)
    return synthetic_database(), (f'SYNTHETIC stand-in ({path} not built): '
                                  f'{SYNTHETIC_FREQUENCIES} frequencies, '
                                  f'{SYNTHETIC_HEADINGS} headings, '
                                  f'{len(SYNTHETIC_FROUDE_NUMBERS)} speeds')


def time_calls(predictor, sea_state, calls, generator, new_sea_state=False):
    """
    Wall and CPU times [ms] of ``calls`` single predictions, speed and heading varied.

    The CPU time (this thread's, ``time.thread_time``) excludes the time the process waits
    for a core, so it is the compute time even on a shared machine; the wall time is what a
    caller sees. ``new_sea_state``: a different Hs on every call (the predictor then
    recomputes its per-sea-state frequency sums), as when a new wave record arrives.
    """
    low, high = predictor.speed_range_m_s
    speeds = generator.uniform(low, high, calls).tolist()
    headings = generator.uniform(0.0, 2.0 * math.pi, calls).tolist()
    if new_sea_state:
        seas = [dataclasses.replace(sea_state, significant_wave_height_m=height) for height in
                sea_state.significant_wave_height_m * generator.uniform(0.9, 1.1, calls)]
    else:
        seas = [sea_state] * calls
    wall = np.empty(calls)
    cpu = np.empty(calls)
    wall_clock, cpu_clock = time.perf_counter, time.thread_time
    for index in range(calls):
        start_cpu = cpu_clock()
        start = wall_clock()
        prediction = predictor.predict(seas[index], speeds[index], headings[index])
        # the criteria are evaluated when first read: the update includes reading their
        # levels, as the node does for /diagnostics
        prediction.check_levels
        wall[index] = wall_clock() - start
        cpu[index] = cpu_clock() - start_cpu
        if not prediction.ok:
            raise RuntimeError(prediction.message)
    return wall * 1e3, cpu * 1e3


def report(label, times):
    """Print median and percentiles of ``times`` [ms]; return the median."""
    median, p90, p99 = np.percentile(times, (50, 90, 99))
    print(f'{label:<48s} median {median:7.4f} ms  p90 {p90:7.4f} ms  p99 {p99:7.4f} ms  '
          f'min {times.min():7.4f} ms')
    return median


def main(argv=None):
    """Run the benchmark and print its figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--calls', type=int, default=20000)
    parser.add_argument('--database', type=Path, default=DEFAULT_DATABASE)
    parser.add_argument('--profile', type=Path, default=DEFAULT_PROFILE)
    arguments = parser.parse_args(argv)
    database, description = load_or_make_database(arguments.database)
    profile = load_profile(arguments.profile)
    start = time.perf_counter()
    predictor = Predictor(database, profile)
    setup_ms = (time.perf_counter() - start) * 1e3
    print(f'database: {description}')
    print(f'grids: {database.wave_frequency.size} frequencies x {database.heading.size} '
          f'headings x {database.speed.size} speeds; profile {profile.name} with '
          f'{len(profile.points)} points, {profile.spreading_direction_count} spreading '
          f'directions')
    print(f'Predictor set-up (precomputed tables): {setup_ms:.1f} ms')
    generator = np.random.default_rng(5)
    # a tank sea for the 4 m model (Hs 8 cm, Tp 1.6 s: λp/L ≈ 1), an ocean sea otherwise
    hs, tp = (0.08, 1.6) if predictor.speed_range_m_s[1] < MODEL_SPEED_LIMIT_M_S else (2.0, 8.0)
    spread = SeaState(hs, tp, gamma=3.3, spreading_s=10.0)
    long_crested = SeaState(hs, tp, gamma=3.3)
    for sea in (spread, long_crested):
        time_calls(predictor, sea, 2000, generator)                     # warm-up, caches
    results = {}
    for label, sea, new_sea_state in (
            ('spread sea (cos-2s, s = 10)', spread, False),
            ('long-crested sea', long_crested, False),
            ('spread sea, new sea state every call', spread, True)):
        calls = arguments.calls if not new_sea_state else max(arguments.calls // 10, 100)
        wall, cpu = time_calls(predictor, sea, calls, generator, new_sea_state)
        results[label] = (report(f'{label}, wall', wall), report(f'{label}, CPU', cpu))
    wall_median, cpu_median = results['spread sea (cos-2s, s = 10)']
    for kind, median in (('wall', wall_median), ('CPU', cpu_median)):
        verdict = 'meets' if median <= GOAL_MEDIAN_MS else 'MISSES'
        print(f'goal: median <= {GOAL_MEDIAN_MS} ms per update in a spread sea ({kind} '
              f'time): {verdict} it ({median:.4f} ms)')
    print(f'load average while running: {" ".join(f"{x:.2f}" for x in os.getloadavg())} '
          f'on {os.cpu_count()} cores')


if __name__ == '__main__':
    main()
