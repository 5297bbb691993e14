# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Offline command-line tool ``twinhull-rao``: one subcommand module per job.

Each module in ``SUBCOMMAND_MODULES`` defines ``register(subparsers)``, which adds its
subcommand(s) and sets ``func`` (taking the parsed arguments, returning an exit status).

``twinhull-rao`` is a batch program, so it keeps freed heap memory in the process
(``hydro.section_solver.retain_heap_memory``): without it glibc returns the section
solves' few-MB temporaries to the system and faults them in again. Measured: 0.56-0.59 ms
against 0.72-0.74 ms per section-frequency of the TW1 midship twin (two alternating runs;
``bench/bench_section.py`` prints both).
"""

import argparse
import importlib
import sys

SUBCOMMAND_MODULES = (
    'twinhull_ros.cli.section_command',
    'twinhull_ros.cli.rao_command',
)


def build_parser():
    """Return the argument parser with every subcommand registered."""
    parser = argparse.ArgumentParser(
        prog='twinhull-rao',
        description='Twin-hull section hydrodynamics, strip theory and RAO databases.')
    subparsers = parser.add_subparsers(dest='command', required=True)
    for module_name in SUBCOMMAND_MODULES:
        importlib.import_module(module_name).register(subparsers)
    return parser


def main(argv=None):
    """Run ``twinhull-rao`` with ``argv`` (default ``sys.argv[1:]``); return exit status."""
    parser = build_parser()
    arguments = parser.parse_args(argv)
    # Imported here: parsing (and --help) stays free of the numerical layers.
    from twinhull_ros.hydro.section_solver import retain_heap_memory
    retain_heap_memory()
    try:
        return arguments.func(arguments)
    except (ValueError, OSError, KeyError) as error:
        print(f'twinhull-rao: error: {error}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
