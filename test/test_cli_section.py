# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""``twinhull-rao section``: parsable CSV with the documented columns, bad input rejected."""

import csv
import io
from pathlib import Path
import subprocess
import sys

import numpy as np
import pytest

from twinhull_ros.cli import main
from twinhull_ros.cli.section_command import COLUMNS, read_offsets
from twinhull_ros.hull import sections
from twinhull_ros.hydro.coefficients import HEAVE, ROLL
from twinhull_ros.hydro.interaction import section_coefficients

PROJECT_ROOT = Path(__file__).resolve().parents[1]
COLUMN_NAMES = [name for name, _ in COLUMNS]


def run_section(capsys, *arguments):
    """Run ``twinhull-rao section`` in-process; return (status, rows as floats, header)."""
    status = main(['section', *arguments])
    output = capsys.readouterr().out
    rows = list(csv.reader(io.StringIO(output)))
    header = rows[0] if rows else []
    values = np.array([[float(cell) for cell in row] for row in rows[1:]])
    return status, values, header


def column(values, name):
    """Return the column ``name`` of a parsed table."""
    return values[:, COLUMN_NAMES.index(name)]


def test_twin_csv_has_documented_header_and_values(capsys):
    """Header = COLUMNS, one row per K T, normalised values equal the library's."""
    status, values, header = run_section(
        capsys, '--shape', 'semicircle', '--draft', '1.0', '--spacing-ratio', '3',
        '--model', 'ohkusu', '--kt-min', '0.4', '--kt-max', '1.2', '--count', '5')
    assert status == 0
    assert header == COLUMN_NAMES
    assert values.shape == (5, len(COLUMNS))
    assert np.all(np.isfinite(values))
    kt = np.linspace(0.4, 1.2, 5)
    np.testing.assert_allclose(column(values, 'KT'), kt, rtol=1e-7)
    demihull = sections.semicircle(1.0)
    omega = np.sqrt(kt * 9.81)
    twin = section_coefficients(demihull, 1.5, omega, 'ohkusu')
    area = 2.0 * demihull.area_m2
    np.testing.assert_allclose(column(values, 'A_heave'),
                               twin.added_mass[:, HEAVE, HEAVE] / (1000.0 * area), rtol=1e-6)
    np.testing.assert_allclose(column(values, 'B_roll'),
                               twin.damping[:, ROLL, ROLL] / (1000.0 * area * omega), rtol=1e-6)
    breadth = 2.0 * (1.5 + 1.0)
    np.testing.assert_allclose(
        column(values, 'F_heave'),
        np.abs(twin.exciting_force[:, HEAVE, 0]) / (1000.0 * 9.81 * breadth), rtol=1e-6)
    assert np.all(column(values, 'hull0_F_sway') > 0.0)


def test_exact_twin_rectangle(capsys):
    """The exact model through the command: twin rectangle B/T = 2, positive damping."""
    status, values, header = run_section(
        capsys, '--shape', 'rectangle', '--half-breadth', '0.18', '--draft', '0.18',
        '--spacing-ratio', '5', '--model', 'exact', '--count', '3', '--panels', '24')
    assert status == 0 and header == COLUMN_NAMES
    assert np.all(column(values, 'B_heave') > 0.0)
    assert np.all(column(values, 'hull0_F_sway') > 0.0)


def test_single_section_every_shape(capsys, tmp_path):
    """Single demihulls of every shape print a table; hull-0 columns are zero."""
    two_columns = tmp_path / 'offsets.csv'
    two_columns.write_text('half_breadth_m,z_m\n0,-0.2\n0.15,-0.15\n0.2,-0.05\n0.2,0\n',
                           encoding='utf-8')
    for shape_arguments in (['--shape', 'semicircle'],
                            ['--shape', 'rectangle', '--half-breadth', '0.36'],
                            ['--shape', 'superellipse'],
                            ['--shape', 'offsets', '--offsets', str(two_columns)]):
        status, values, header = run_section(capsys, *shape_arguments, '--model', 'none',
                                             '--count', '3', '--panels', '20')
        assert status == 0, shape_arguments
        assert header == COLUMN_NAMES
        assert values.shape == (3, len(COLUMNS))
        assert np.all(column(values, 'hull0_F_sway') == 0.0)
        assert np.all(column(values, 'A_heave') > 0.0)


def test_offsets_station_table_takes_the_nearest_station(tmp_path):
    """The layout of ohkusu_demihull_offsets.csv: the station nearest --station-x."""
    z_m = np.array([0.0, -0.09, -0.18])
    table = tmp_path / 'stations.csv'
    table.write_text('# half breadths\nx_m,z=0,z=-0.09,z=-0.18\n'
                     '-1,0.10,0.08,0.0\n0,0.18,0.17,0.0\n1,0.12,0.09,0.0\n',
                     encoding='utf-8')
    half_breadths, heights = read_offsets(table, station_x_m=0.2)
    np.testing.assert_array_equal(heights, z_m)
    np.testing.assert_array_equal(half_breadths, [0.18, 0.17, 0.0])
    half_breadths, _ = read_offsets(table, station_x_m=0.8)
    np.testing.assert_array_equal(half_breadths, [0.12, 0.09, 0.0])


@pytest.mark.parametrize('arguments', [
    ['--shape', 'cylinder'],
    ['--model', 'ohkusu-takaki'],
    ['--draft', '-1'],
    ['--count', '0'],
    ['--kt-min', 'abc'],
])
def test_bad_arguments_rejected_by_the_parser(capsys, arguments):
    """Invalid option values end with argparse's message and exit status 2."""
    with pytest.raises(SystemExit) as stop:
        main(['section', *arguments])
    assert stop.value.code == 2
    assert 'error' in capsys.readouterr().err


@pytest.mark.parametrize('arguments, message', [
    (['--kt-min', '2', '--kt-max', '1'], 'below'),
    (['--spacing-ratio', '1.5'], 'does not exceed'),
    (['--shape', 'offsets'], 'needs --offsets'),
    (['--shape', 'offsets', '--offsets', '/nonexistent/offsets.csv'], 'No such file'),
    (['--shape', 'semicircle', '--half-breadth', '0.3'], 'semicircle'),
])
def test_inconsistent_arguments_give_a_clear_error(capsys, arguments, message):
    """Consistent-looking but impossible requests: a message and a non-zero status."""
    status = main(['section', '--model', 'none', '--count', '2', *arguments])
    captured = capsys.readouterr()
    assert status != 0
    assert message in captured.err
    assert captured.out == ''


def test_help_documents_every_column():
    """``--help`` lists every CSV column with its normalisation."""
    result = subprocess.run(
        [sys.executable, '-c', 'import sys; from twinhull_ros.cli import main; '
         'sys.exit(main(sys.argv[1:]))', 'section', '--help'],
        capture_output=True, text=True, cwd=PROJECT_ROOT, timeout=60, check=False)
    assert result.returncode == 0, result.stderr
    for name, meaning in COLUMNS:
        assert name in result.stdout
        assert meaning.split()[0] in result.stdout
    assert 'rho S' in result.stdout


def test_docs_list_every_column():
    """docs/theory_interaction.md documents the same columns as the command."""
    text = (PROJECT_ROOT / 'docs' / 'theory_interaction.md').read_text(encoding='utf-8')
    for name, meaning in COLUMNS:
        assert f'| `{name}` | {meaning} |' in text, name


def test_the_command_keeps_freed_heap_memory(monkeypatch, capsys):
    """twinhull-rao is a batch program: it asks for retain_heap_memory once per run."""
    from twinhull_ros.hydro import section_solver
    calls = []
    monkeypatch.setattr(section_solver, 'retain_heap_memory', lambda: calls.append(1))
    assert main(['section', '--shape', 'semicircle', '--count', '2']) == 0
    capsys.readouterr()
    assert calls == [1]
