# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark the exact 2D section solver; print the figures.

1. Median time per section per frequency of the twin TW midship section (2P = 0.54 m) at
   the default resolution, solved for 60 frequencies K T 0.1-3 at once (goal <= 1 ms on the
   2-core machine), also as process CPU time; 240 frequencies K T 0.01-6 (the range of a
   strip-theory table); one frequency per call with the section's geometry cached and cold.
2. All TW1 stations (41, from the analytic hull form of shared/reference/ohkusu_models.md)
   x 60 frequencies, identical sections cached (the parallel middle body is one section).

BLAS runs single-threaded unless OPENBLAS_NUM_THREADS is set: the matrices are small, and on
a shared 2-core machine threads only contend. Run from the repository root::

    python bench/bench_section.py [--repeats 7]
"""

import argparse
import os
import statistics
import sys
import time

os.environ.setdefault('OPENBLAS_NUM_THREADS', '1')

import numpy as np  # noqa: E402

REPOSITORY = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, REPOSITORY)

from twinhull_ros.hull import sections  # noqa: E402
from twinhull_ros.hydro import section_solver  # noqa: E402
from twinhull_ros.hydro.section_solver import solve_section  # noqa: E402

LENGTH_M = 4.0
HALF_BREADTH_M = 0.18
DRAFT_M = 0.18
TW1_HALF_SEPARATION_M = 0.27
STATIONS = 41
FREQUENCIES = 60
GRAVITY = 9.81
TABLE_FREQUENCIES = 240
TABLE_KT_MIN = 0.01
TABLE_KT_MAX = 6.0


def _frequencies():
    kt = np.linspace(0.1, 3.0, FREQUENCIES)
    return np.sqrt(kt / DRAFT_M * GRAVITY)


def _station_half_breadth(x):
    """Waterline half breadth y_w(x) [m] of the shared demihull form."""
    parallel = 0.3 * LENGTH_M
    if abs(x) <= parallel:
        return HALF_BREADTH_M
    return HALF_BREADTH_M * (1.0 - ((abs(x) - parallel) / (0.2 * LENGTH_M)) ** 2)


def _time(function, repeats):
    """Median wall time [s] of ``function()`` over ``repeats`` calls (after one warm-up)."""
    return _time_wall_and_cpu(function, repeats)[0]


def _time_wall_and_cpu(function, repeats):
    """Median wall and process CPU times [s] of ``function()`` (after one warm-up)."""
    function()
    wall, cpu = [], []
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        function()
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return statistics.median(wall), statistics.median(cpu)


def _load():
    """Return the 1-minute load average of the machine (the figures depend on it)."""
    return os.getloadavg()[0] if hasattr(os, 'getloadavg') else float('nan')


def main():
    """Run the benchmarks and print their figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--repeats', type=int, default=7)
    repeats = parser.parse_args().repeats
    omega = _frequencies()
    midship = sections.superellipse(HALF_BREADTH_M, DRAFT_M)
    print(f'BLAS threads: OPENBLAS_NUM_THREADS={os.environ["OPENBLAS_NUM_THREADS"]}, '
          f'default panels per demihull: {sections.DEFAULT_PANELS_PER_DEMIHULL}')

    print(f'load average (1 min) at start: {_load():.2f} on {os.cpu_count()} CPUs')
    batch, batch_cpu = _time_wall_and_cpu(
        lambda: solve_section(midship, omega, half_separation_m=TW1_HALF_SEPARATION_M),
        repeats)
    print(f'twin TW midship, {FREQUENCIES} frequencies per call: '
          f'{batch / FREQUENCIES * 1e3:.3f} ms per section per frequency (median of '
          f'{repeats}; goal <= 1 ms)')
    print(f'  the same, process CPU time: {batch_cpu / FREQUENCIES * 1e3:.3f} ms per section '
          'per frequency (less sensitive to other load)')
    table_omega = np.sqrt(np.linspace(TABLE_KT_MIN, TABLE_KT_MAX, TABLE_FREQUENCIES)
                          / DRAFT_M * GRAVITY)
    table = _time(lambda: solve_section(midship, table_omega,
                                        half_separation_m=TW1_HALF_SEPARATION_M),
                  max(1, repeats // 3))
    print(f'twin TW midship, {TABLE_FREQUENCIES} frequencies K T {TABLE_KT_MIN:g}-'
          f'{TABLE_KT_MAX:g} (a strip-theory table): '
          f'{table / TABLE_FREQUENCIES * 1e3:.3f} ms per section per frequency')
    single = _time(lambda: solve_section(midship, omega[FREQUENCIES // 2:FREQUENCIES // 2 + 1],
                                         half_separation_m=TW1_HALF_SEPARATION_M), repeats)
    print(f'twin TW midship, 1 frequency per call, geometry cached: {single * 1e3:.3f} ms')

    def cold():
        section_solver._SOLVER_CACHE.clear()
        solve_section(midship, omega[FREQUENCIES // 2:FREQUENCIES // 2 + 1],
                      half_separation_m=TW1_HALF_SEPARATION_M)

    print(f'twin TW midship, 1 frequency, cold (geometry set-up included): '
          f'{_time(cold, repeats) * 1e3:.3f} ms')

    def all_stations():
        cache = {}
        for x in np.linspace(-0.5 * LENGTH_M, 0.5 * LENGTH_M, STATIONS):
            half_breadth = round(_station_half_breadth(x), 12)
            if half_breadth <= 0.0 or half_breadth in cache:
                continue
            contour = sections.superellipse(half_breadth, DRAFT_M)
            cache[half_breadth] = solve_section(contour, omega,
                                                half_separation_m=TW1_HALF_SEPARATION_M)
        return len(cache)

    section_solver._SOLVER_CACHE.clear()
    start = time.perf_counter()
    distinct = all_stations()
    elapsed = time.perf_counter() - start
    print(f'all TW1 stations ({STATIONS}, {distinct} distinct) x {FREQUENCIES} frequencies: '
          f'{elapsed:.2f} s ({elapsed / (distinct * FREQUENCIES) * 1e3:.3f} ms per distinct '
          'section-frequency)')
    # Last, as it changes the whole process: glibc no longer trims the heap between chunks.
    if section_solver.retain_heap_memory():
        retained, retained_cpu = _time_wall_and_cpu(
            lambda: solve_section(midship, omega, half_separation_m=TW1_HALF_SEPARATION_M),
            repeats)
        print(f'twin TW midship, {FREQUENCIES} frequencies per call, after '
              f'section_solver.retain_heap_memory() (as twinhull-rao runs): '
              f'{retained / FREQUENCIES * 1e3:.3f} ms per section per frequency '
              f'(CPU {retained_cpu / FREQUENCIES * 1e3:.3f} ms; goal <= 1 ms)')
    print(f'load average (1 min) at end: {_load():.2f}')


if __name__ == '__main__':
    main()
