# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Build an RAO database over wave frequency, heading and speed from a vessel.

The physics is ``strip.motions.compute_responses``; this module chooses the grids, calls
it once for the whole (speed, heading, frequency) grid, completes the full circle of
headings by port/starboard mirroring and writes complete metadata.

Mirror rule (docs/database_format.md): the ship is symmetric about its centre plane, so
the problem at heading 2π − β is the image of the problem at β in the plane y = 0. The
incident wave crest stays at O, so phases are unchanged, and every response either keeps
its value (symmetric) or changes its sign (antisymmetric, ``MIRROR_SIGNS``). The starboard
demihull's image is the port demihull, whose bridge loads are the reactions of the
starboard ones: the split force and split moment (F_y, M_x on the starboard demihull)
are therefore symmetric, and the pitch-connecting moment (M_y) antisymmetric.
"""

import math
import os
import time

import numpy as np

from twinhull_ros.rao.database import database_metadata
from twinhull_ros.rao.database import MINIMUM_HEADINGS
from twinhull_ros.rao.database import RaoDatabase
from twinhull_ros.rao.database import uniform_heading_grid
from twinhull_ros.rao.database import validate_database

MIRROR_SIGNS = {
    'sway': -1.0, 'heave': 1.0, 'roll': -1.0, 'pitch': 1.0, 'yaw': -1.0,
    'vertical_bending_moment': 1.0, 'vertical_shear_force': 1.0,
    'split_force': 1.0, 'split_moment': 1.0, 'pitch_connecting_moment': -1.0,
}
"""Factor relating a response at heading 2π − β to the one at β (port/starboard image)."""

HALF_CIRCLE_DEG = 180.0
"""Headings 0..180° describe the full circle by mirroring."""

FULL_CIRCLE_DEG = 360.0
"""Degrees of the full circle."""

DEFAULT_HEADING_STEP_DEG = 15.0
"""Default heading spacing [deg]: 0, 15, ..., 180 computed, 195..345 mirrored."""

DEFAULT_FROUDE_NUMBERS = (0.0, 0.1, 0.2, 0.3, 0.4)
"""Default speeds as Froude numbers U / sqrt(g L)."""

DEFAULT_NONDIMENSIONAL_FREQUENCY = (0.4, 7.2, 80)
"""Default wave frequencies: (first, last, count) of ω·sqrt(L/g), uniform in ω.

For L = 4 m (TW1) this is 0.63..11.3 rad/s (λ/L 39..0.12, K·T up to 2.3 at T = 0.18 m);
for the 40 m vessel 0.20..3.57 rad/s, which covers sea spectra with peak periods 3..20 s.
"""

GRID_TOLERANCE_DEG = 1e-6
"""Tolerance [deg] of the heading grid checks."""


def default_wave_frequency(length_m, gravity, grid=DEFAULT_NONDIMENSIONAL_FREQUENCY):
    """
    Return the default wave frequency grid [rad/s], shape (count,).

    Parameters
    ----------
    length_m : float
        Ship length L [m] that makes the grid nondimensional.
    gravity : float
        g [m/s²].
    grid : (float, float, int)
        First and last ω·sqrt(L/g) and the number of frequencies.

    """
    first, last, count = grid
    return np.linspace(first, last, int(count)) * math.sqrt(gravity / length_m)


def full_circle_headings_deg(heading_deg):
    """
    Return the full-circle grid described by ``heading_deg`` and whether it is a half.

    Parameters
    ----------
    heading_deg : (N,) float
        Either the half circle 0, s, ..., 180 (completed by mirroring) or the full circle
        0, s, ..., 360 − s, uniform with step s [deg].

    Returns
    -------
    (B,) float uniform full-circle headings [deg] and True when a half circle was given.

    """
    heading_deg = np.asarray(heading_deg, dtype=float).reshape(-1)
    if heading_deg.size < 2 or heading_deg[0] != 0.0:
        raise ValueError(f'headings must start at 0 deg, got {heading_deg}')
    step = heading_deg[1] - heading_deg[0]
    if step <= 0.0 or np.max(np.abs(np.diff(heading_deg) - step)) > GRID_TOLERANCE_DEG:
        raise ValueError(f'headings must be uniform and ascending, got {heading_deg}')
    count = FULL_CIRCLE_DEG / step
    if abs(count - round(count)) > GRID_TOLERANCE_DEG or round(count) < MINIMUM_HEADINGS:
        raise ValueError(
            f'heading step {step:g} deg must divide 360 deg at least {MINIMUM_HEADINGS} times')
    full = np.rad2deg(uniform_heading_grid(int(round(count))))
    if abs(heading_deg[-1] - HALF_CIRCLE_DEG) <= GRID_TOLERANCE_DEG:
        return full, True
    if abs(heading_deg[-1] - (FULL_CIRCLE_DEG - step)) <= GRID_TOLERANCE_DEG:
        return full, False
    raise ValueError(
        'headings must cover 0..180 deg (mirrored) or 0..360 deg less one step, '
        f'got {heading_deg[0]:g}..{heading_deg[-1]:g} deg')


def mirror_half_circle(rao_half, response_names, number_of_headings):
    """
    Complete headings 0..π to the full circle with the port/starboard mirror rule.

    Parameters
    ----------
    rao_half : (U, H, R, W) complex
        RAOs at the full-circle grid headings 2πk/B for k = 0..H−1, H = B // 2 + 1.
    response_names : sequence of str
        Names of the R responses, each a key of ``MIRROR_SIGNS``.
    number_of_headings : int
        B, the number of full-circle headings.

    Returns
    -------
    (U, B, R, W) complex, heading 2πk/B for k > B/2 from 2π(B − k)/B times its sign.

    """
    unknown = [name for name in response_names if name not in MIRROR_SIGNS]
    if unknown:
        raise ValueError(f'no mirror rule for responses {unknown}; build without mirroring')
    computed = number_of_headings // 2 + 1
    if rao_half.shape[1] != computed:
        raise ValueError(
            f'need {computed} headings 0..180 deg for {number_of_headings} in the full '
            f'circle, got {rao_half.shape[1]}')
    signs = np.array([MIRROR_SIGNS[name] for name in response_names])
    images = number_of_headings - np.arange(computed, number_of_headings)
    mirrored = rao_half[:, images] * signs[np.newaxis, np.newaxis, :, np.newaxis]
    return np.concatenate([rao_half, mirrored], axis=1)


def _load_vessel(vessel):
    """Return (vessel object, source file or None) for a path or a vessel object."""
    if isinstance(vessel, (str, os.PathLike)):
        from twinhull_ros.hull.vessel import load_vessel
        return load_vessel(vessel), os.fspath(vessel)
    return vessel, None


def vessel_description(vessel, source=None):
    """
    Return the JSON-serialisable facts of ``vessel`` stored in the database metadata.

    Parameters
    ----------
    vessel : hull.vessel.Vessel
        The vessel (``describe()`` gives its facts when it has that method).
    source : str, optional
        The vessel file it came from.

    """
    if hasattr(vessel, 'describe'):
        facts = dict(vessel.describe())
    else:
        facts = {}
        for name in ('name', 'length_m', 'rho', 'gravity', 'mass_kg', 'half_separation_m',
                     'draft_m', 'number_of_stations'):
            if hasattr(vessel, name):
                facts[name] = getattr(vessel, name)
    facts['centre_of_gravity_m'] = [float(v) for v in np.asarray(vessel.centre_of_gravity)]
    if source is not None:
        facts['source_file'] = source
    return _json_ready(facts)


def _section_solver_options(vessel):
    """Return the section solver options the strip theory uses for ``vessel`` (JSON), or None."""
    if not hasattr(vessel, 'irregular_frequency_method'):
        return None  # a stand-in vessel of a test: no section solves
    from twinhull_ros.hull.sections import DEFAULT_PANELS_PER_DEMIHULL
    from twinhull_ros.strip.motions import section_options
    panels, method = section_options(vessel)
    return {'panels_per_demihull': DEFAULT_PANELS_PER_DEMIHULL if panels is None else panels,
            'irregular_frequency_method': method}


def _json_ready(value):
    """Convert numpy scalars/arrays and tuples inside ``value`` to plain JSON types."""
    if isinstance(value, dict):
        return {str(key): _json_ready(item) for key, item in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_json_ready(item) for item in value]
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    return value


def speeds_from_options(speed, froude_numbers, length_m, gravity):
    """
    Return the speed grid [m/s] from speeds or Froude numbers (exactly one given).

    Parameters
    ----------
    speed : (U,) float or None
        Speeds through the water [m/s].
    froude_numbers : (U,) float or None
        Froude numbers U / sqrt(g L).
    length_m, gravity : float
        L [m] and g [m/s²] of the Froude number.

    """
    if (speed is None) == (froude_numbers is None):
        raise ValueError('give exactly one of speed (m/s) and froude_numbers')
    if speed is None:
        speed = np.asarray(froude_numbers, dtype=float) * math.sqrt(gravity * length_m)
    speed = np.asarray(speed, dtype=float).reshape(-1)
    if speed.size < 1 or speed[0] != 0.0 or np.any(np.diff(speed) <= 0.0):
        raise ValueError(f'speeds must start at 0 and be strictly ascending, got {speed}')
    if not np.all(np.isfinite(speed)):
        raise ValueError(f'speeds must be finite, got {speed}')
    return speed


def _default_compute():
    """Return H3's ``strip.motions.compute_responses`` (imported late: heavy layer)."""
    from twinhull_ros.strip.motions import compute_responses
    return compute_responses


def build_database(vessel, *, wave_frequency=None, heading_deg=None, speed=None,
                   froude_numbers=None, model='exact', progress=None, mirror=True,
                   compute=None, extra_options=None):
    """
    Build the RAO database of ``vessel``.

    Parameters
    ----------
    vessel : str, os.PathLike or hull.vessel.Vessel
        A vessel file (config/vessels/*.yaml) or a loaded vessel.
    wave_frequency : (W,) float, optional
        Wave frequencies [rad/s], ascending; default ``default_wave_frequency``.
    heading_deg : (N,) float, optional
        Headings [deg], 0..180 (mirrored to the full circle) or 0..360 − step, uniform;
        default every ``DEFAULT_HEADING_STEP_DEG`` over 0..180.
    speed, froude_numbers : (U,) float, optional
        Speeds [m/s] or Froude numbers, starting at 0; default ``DEFAULT_FROUDE_NUMBERS``.
    model : str
        Interaction model 'exact', 'ohkusu' or 'none'.
    progress : callable(str), optional
        Print-like callback for progress lines (e.g. ``print``).
    mirror : bool
        Compute the headings 0..180 deg only and complete the circle by the mirror rule
        (``MIRROR_SIGNS``); False computes every heading of the full circle directly.
        Either way the database holds the full circle with the step of ``heading_deg``.
    compute : callable, optional
        Replacement of ``strip.motions.compute_responses`` (same signature), for tests.
    extra_options : dict, optional
        More JSON facts for ``metadata['build_options']`` (e.g. the CLI command line).

    Returns
    -------
    RaoDatabase with complete metadata (``save_database`` accepts it).

    """
    started = time.perf_counter()
    report = progress if progress is not None else _silent
    vessel, source = _load_vessel(vessel)
    length_m, gravity = float(vessel.length_m), float(vessel.gravity)
    if wave_frequency is None:
        wave_frequency = default_wave_frequency(length_m, gravity)
    wave_frequency = np.asarray(wave_frequency, dtype=float).reshape(-1)
    if heading_deg is None:
        heading_deg = np.arange(0.0, HALF_CIRCLE_DEG + DEFAULT_HEADING_STEP_DEG / 2,
                                DEFAULT_HEADING_STEP_DEG)
    if speed is None and froude_numbers is None:
        froude_numbers = DEFAULT_FROUDE_NUMBERS
    speeds = speeds_from_options(speed, froude_numbers, length_m, gravity)
    full_deg, _ = full_circle_headings_deg(heading_deg)
    heading = uniform_heading_grid(full_deg.size)
    computed = heading[:full_deg.size // 2 + 1] if mirror else heading
    compute = compute if compute is not None else _default_compute()
    report(f'building RAO database of {getattr(vessel, "name", "vessel")} ({model}): '
           f'{wave_frequency.size} wave frequencies x {computed.size} headings computed '
           f'({heading.size} in the full circle) x {speeds.size} speeds')

    def forward_progress(fraction, message=''):
        report(f'  {100.0 * fraction:5.1f} % {message}')

    rao, names = compute(vessel, wave_frequency, computed, speeds, model=model,
                         progress=forward_progress)
    rao = np.asarray(rao, dtype=complex)
    names = tuple(names)
    expected = (speeds.size, computed.size, len(names), wave_frequency.size)
    if rao.shape != expected:
        raise ValueError(f'compute_responses returned shape {rao.shape}, expected {expected}')
    if mirror:
        rao = mirror_half_circle(rao, names, heading.size)
    elapsed = time.perf_counter() - started
    options = {
        'wave_frequency_rad_s': wave_frequency.tolist(),
        'heading_deg': np.asarray(heading_deg, dtype=float).tolist(),
        'speed_m_s': speeds.tolist(),
        'froude_numbers': (speeds / math.sqrt(gravity * length_m)).tolist(),
        'mirror': bool(mirror),
        'mirror_signs': {name: MIRROR_SIGNS[name] for name in names} if mirror else None,
        'section_solver': _section_solver_options(vessel),
        'build_seconds': round(elapsed, 3),
    }
    options.update(_json_ready(extra_options or {}))
    database = RaoDatabase(
        wave_frequency=wave_frequency,
        heading=heading,
        speed=speeds,
        response_names=names,
        rao=rao,
        centre_of_gravity=np.asarray(vessel.centre_of_gravity, dtype=float),
        metadata=database_metadata(
            vessel=vessel_description(vessel, source),
            # a monohull has no interaction: the strip theory ignores the model there
            interaction_model='single' if getattr(vessel, 'number_of_demihulls', 2) == 1
            else model,
            rho=vessel.rho,
            gravity=gravity,
            build_options=options,
        ),
    )
    validate_database(database, required_responses=())
    report(f'built in {elapsed:.2f} s: rao array {rao.shape} (U, B, R, W)')
    return database


def _silent(message):
    """Ignore a progress message."""
