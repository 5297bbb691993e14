# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Hydrodynamic interaction between the two demihulls of a twin section, by model name.

``section_coefficients(demihull, half_separation_m, omega, model=...)`` is the one entry
point the strip theory uses. The models are

``exact``
    one boundary-integral solve over both demihulls (``section_solver.solve_section``);
``ohkusu``
    the wave-interaction method of Ohkusu (multihull paper I, summarised in Ohkusu & Takaki
    II, eq. 4-7 and 17-19): each demihull sees the plane progressive waves radiated and
    scattered by the other one, summed over all reflections in the gap (a geometric series),
    built from single-demihull quantities only;
``none``
    two isolated demihulls, each responding to the undisturbed incident wave (paper II,
    eq. 14-15), coefficients summed.

The derivation, with the complete multiple-reflection series, is in
``docs/theory_interaction.md``. Conventions are those of ``docs/conventions.md``; in
particular a demihull's local modes are sway, heave and roll about its own centre
(y_h, z_r), and the twin's roll is about the reference point (y_r, z_r).

Shapes use ``F`` frequencies, ``N`` panels, ``H`` demihulls, ``C`` columns (the three
radiation modes, then the two beam-wave directions).
"""

from collections import OrderedDict

import numpy as np

from twinhull_ros.constants import GRAVITY_M_S2, RHO_FRESH_WATER_KG_M3
from twinhull_ros.hydro.coefficients import HEAVE, N_MODES, ROLL, SectionCoefficients, SWAY
from twinhull_ros.hydro.section_solver import (
    DEFAULT_IRREGULAR_FREQUENCY_METHOD, solve_section, validate_irregular_frequency_method)

INTERACTION_MODELS = ('exact', 'ohkusu', 'none')
"""Names accepted by ``section_coefficients(model=...)``."""

N_BEAM_DIRECTIONS = 2
"""Beam-wave directions: 0 travelling towards +y, 1 towards −y."""

TRANSPARENT_HEAVE_PHASE, TRANSPARENT_SWAY_PHASE = 1j, 1.0
"""Radiation phases of a section too small to radiate (R = 0, T = 1): the K → 0 limit."""

N_TWIN_HULLS = 2
"""Demihulls of a twin section."""

SOLVE_CACHE_SIZE = 64
"""Section solves kept for reuse (``ohkusu`` and ``none`` need only the single one)."""

_SOLVE_CACHE = OrderedDict()


def validate_model(model):
    """Return ``model`` if it is a known interaction model, else raise ValueError."""
    if model not in INTERACTION_MODELS:
        raise ValueError(
            f'unknown interaction model {model!r}; choose one of {INTERACTION_MODELS}')
    return model


def _contour_key(demihull):
    """Return a hashable key that identifies the geometry of ``demihull``."""
    points = np.ascontiguousarray(np.asarray(demihull.half_points, dtype=float))
    return (points.shape, points.tobytes())


def cached_solve(demihull, omega, *, half_separation_m=None, rho, gravity,
                 reference_point=(0.0, 0.0), panels_per_demihull=None,
                 irregular_frequency_method=DEFAULT_IRREGULAR_FREQUENCY_METHOD):
    """
    Return ``section_solver.solve_section`` for these arguments, reusing an earlier solve.

    Identical sections recur along a ship (a parallel middle body) and the ``ohkusu`` and
    ``none`` models of every spacing share one single-demihull solve, so solves are kept
    (least recently used first out, ``SOLVE_CACHE_SIZE`` of them). The result is shared:
    callers must not modify its arrays.

    Parameters
    ----------
    demihull : twinhull_ros.hull.sections.DemihullContour
        The demihull about its own centre plane.
    omega : (F,) float
        Circular frequencies [rad/s].
    half_separation_m : float or None
        P [m], None for the single demihull.
    rho : float
        Density [kg/m³].
    gravity : float
        Gravity [m/s²].
    reference_point : (2,) float
        (y_r, z_r) [m] of the roll axis.
    panels_per_demihull : int or None
        Panel count (None: the solver's default).
    irregular_frequency_method : str
        ``section_solver.IRREGULAR_FREQUENCY_METHODS`` (default ``'auto'``).

    Returns
    -------
    SectionCoefficients
        ``model`` 'single' or 'exact'.

    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    reference_point = tuple(float(value) for value in reference_point)
    key = (_contour_key(demihull), omega.tobytes(), half_separation_m, float(rho),
           float(gravity), reference_point, panels_per_demihull, irregular_frequency_method)
    cached = _SOLVE_CACHE.get(key)
    if cached is not None:
        _SOLVE_CACHE.move_to_end(key)
        return cached
    solved = solve_section(
        demihull, omega, half_separation_m=half_separation_m, rho=rho, gravity=gravity,
        reference_point=reference_point, panels_per_demihull=panels_per_demihull,
        irregular_frequency_method=irregular_frequency_method)
    _SOLVE_CACHE[key] = solved
    if len(_SOLVE_CACHE) > SOLVE_CACHE_SIZE:
        _SOLVE_CACHE.popitem(last=False)
    return solved


def single_demihull_coefficients(demihull, omega, *, rho, gravity, roll_axis_z_m=0.0,
                                 panels_per_demihull=None,
                                 irregular_frequency_method=DEFAULT_IRREGULAR_FREQUENCY_METHOD):
    """
    Solve (or reuse) the isolated demihull, roll about its own centre (0, z_r).

    Parameters
    ----------
    demihull : twinhull_ros.hull.sections.DemihullContour
        The demihull about its own centre plane.
    omega : (F,) float
        Circular frequencies [rad/s].
    rho : float
        Density [kg/m³].
    gravity : float
        Gravity [m/s²].
    roll_axis_z_m : float
        z_r [m] of the roll axis.
    panels_per_demihull : int or None
        Panel count (None: the solver's default).
    irregular_frequency_method : str
        ``section_solver.IRREGULAR_FREQUENCY_METHODS`` (default ``'auto'``).

    Returns
    -------
    SectionCoefficients
        ``model == 'single'``, hull centre y = 0.

    """
    return cached_solve(demihull, omega, rho=rho, gravity=gravity,
                        reference_point=(0.0, roll_axis_z_m),
                        panels_per_demihull=panels_per_demihull,
                        irregular_frequency_method=irregular_frequency_method)


def clear_cache():
    """Forget every cached solve."""
    _SOLVE_CACHE.clear()


def hull_motion_matrices(hull_centres_y, reference_y):
    """
    Map the twin section's modes to each demihull's local modes.

    A rigid roll θ about (y_r, z_r) is, for demihull h, a roll θ about its own centre
    (y_h, z_r) plus a heave (y_h − y_r) θ; sway and heave are the same for every hull.

    Parameters
    ----------
    hull_centres_y : (H,) float
        y_h [m].
    reference_y : float
        y_r [m] of the twin's roll axis.

    Returns
    -------
    (H, 3, 3) float
        ``M[h, k, j]``: local mode k of hull h per unit twin mode j [m/m, m/rad, rad/rad].
        The generalised force of the twin is ``sum_h M[h].T @ F_h`` for local forces F_h
        (F_y, F_z, M_x about (y_h, z_r)).

    """
    centres = np.asarray(hull_centres_y, dtype=float)
    matrices = np.zeros((centres.size, N_MODES, N_MODES))
    matrices[:, SWAY, SWAY] = 1.0
    matrices[:, HEAVE, HEAVE] = 1.0
    matrices[:, ROLL, ROLL] = 1.0
    matrices[:, HEAVE, ROLL] = centres - reference_y
    return matrices


def incident_wave_potential(points_yz, omega, gravity):
    """
    Return the incident beam-wave potential per unit amplitude at points.

    Wave elevation Re{e^{i(ωt ∓ K y)}} (crest at y = 0 at t = 0), potential φ with
    ζ = −(1/g) ∂Φ/∂t: φ = (i g / ω) e^{K z ∓ i K y}.

    Parameters
    ----------
    points_yz : (N, 2) float
        (y, z) [m].
    omega : (F,) float
        [rad/s].
    gravity : float
        [m/s²].

    Returns
    -------
    (F, N, 2) complex
        [m²/s per m]; last axis direction 0 (towards +y), 1 (towards −y).

    """
    omega = np.asarray(omega, dtype=float)[:, None]
    wave_number = omega ** 2 / gravity
    y, z = points_yz[None, :, 0], points_yz[None, :, 1]
    amplitude = 1j * gravity / omega * np.exp(wave_number * z)
    return np.stack(
        (amplitude * np.exp(-1j * wave_number * y), amplitude * np.exp(1j * wave_number * y)),
        axis=-1)


def haskind_exciting_force(far_field_amplitude, wave_number, rho, gravity):
    """
    Return the beam-wave exciting force from the radiation far field (Haskind).

    F_j(towards +y) = i (ρ g / K) a_j^−,  F_j(towards −y) = i (ρ g / K) a_j^+
    (e^{+iωt}; a wave meets the body from the side it radiates into).

    Parameters
    ----------
    far_field_amplitude : (F, 3, 2) complex
        a_j^± (last axis 0 → +∞, 1 → −∞).
    wave_number : (F,) float
        K [1/m].
    rho : float
        Density [kg/m³].
    gravity : float
        Gravity [m/s²].

    Returns
    -------
    (F, 3, 2) complex
        Per unit incident amplitude; last axis beam direction.

    """
    factor = (1j * rho * gravity / wave_number)[:, None, None]
    return factor * far_field_amplitude[:, :, ::-1]


def far_field_damping(far_field_amplitude, omega, rho, gravity):
    """
    Return the damping matrix that radiates the given far-field waves (energy relation).

    B_ij = ρ g² Re(a_i^+ conj(a_j^+) + a_i^− conj(a_j^−)) / (2 ω³); its diagonal is the
    radiated-energy identity of ``docs/conventions.md``.

    Parameters
    ----------
    far_field_amplitude : (F, 3, 2) complex
        a_j^± (last axis 0 → +∞, 1 → −∞) per unit motion amplitude.
    omega : (F,) float
        [rad/s].
    rho : float
        Density [kg/m³].
    gravity : float
        Gravity [m/s²].

    Returns
    -------
    (F, 3, 3) float
        [kg/(m·s), kg/s, kg·m/(m·s)].

    """
    product = np.einsum('fis,fjs->fij', far_field_amplitude, far_field_amplitude.conj())
    return rho * gravity ** 2 * product.real / (2.0 * omega[:, None, None] ** 3)


def _twin_panels(single, hull_centres_y):
    """Place the single demihull's panels at every hull centre (hull 0 first)."""
    midpoints = np.concatenate(
        [single.panel_midpoints + np.array([centre, 0.0]) for centre in hull_centres_y])
    count = single.panel_lengths.size
    return {
        'panel_midpoints': midpoints,
        'panel_normals': np.tile(single.panel_normals, (len(hull_centres_y), 1)),
        'panel_lengths': np.tile(single.panel_lengths, len(hull_centres_y)),
        'panel_hull': np.repeat(np.arange(len(hull_centres_y)), count),
    }


def _incident_phase(wave_number, hull_centres_y):
    """Return the incident waves' complex amplitude at each hull centre, (F, H, 2)."""
    phase = wave_number[:, None] * np.asarray(hull_centres_y)[None, :]
    return np.stack((np.exp(-1j * phase), np.exp(1j * phase)), axis=-1)


def _unit_phase(amplitude, default):
    """Return amplitude/|amplitude|, or ``default`` where the amplitude vanishes."""
    magnitude = np.abs(amplitude)
    radiates = magnitude > 0.0
    return np.where(radiates, amplitude / np.where(radiates, magnitude, 1.0), default)


def demihull_scattering(single):
    """
    Return the isolated demihull's reflection and transmission from its radiation phases.

    For a section symmetric about its centre plane and a lossless fluid the symmetric and
    antisymmetric scattering problems are fixed by the heave and sway radiation phases
    (Ohkusu & Takaki, eq. 6): R = iH⁺ = −(e^{2iε_heave} + e^{2iε_sway}) / 2 and
    T = 1 + iH⁻ = (e^{2iε_sway} − e^{2iε_heave}) / 2, the same for both directions, so
    |R|² + |T|² = 1 exactly and the wave exchange cannot create or lose energy.

    Parameters
    ----------
    single : SectionCoefficients
        The isolated demihull (hull centre y = 0).

    Returns
    -------
    reflection, transmission : (F, 2) complex
        Per beam direction, phase referred to the demihull centre.

    """
    far = single.far_field_amplitude[:, :, 0]
    heave_phase = _unit_phase(far[:, HEAVE], TRANSPARENT_HEAVE_PHASE)
    sway_phase = _unit_phase(far[:, SWAY], TRANSPARENT_SWAY_PHASE)
    reflection = -0.5 * (heave_phase ** 2 + sway_phase ** 2)
    transmission = 0.5 * (sway_phase ** 2 - heave_phase ** 2)
    return (np.repeat(reflection[:, None], N_BEAM_DIRECTIONS, axis=1),
            np.repeat(transmission[:, None], N_BEAM_DIRECTIONS, axis=1))


def _gap_interaction(single, half_separation_m, motion):
    """
    Solve the plane-wave exchange between the demihulls (all reflections in the gap).

    Parameters
    ----------
    single : SectionCoefficients
        The isolated demihull (roll about its centre).
    half_separation_m : float
        P [m].
    motion : (H, 3, 3) float
        ``hull_motion_matrices``.

    Returns
    -------
    incoming : (F, H, 2, C) complex
        Amplitude of the waves arriving at hull h from its starboard side (travelling +y,
        index 0) and from its port side (travelling −y, index 1), local phase at y_h, per
        column (3 twin radiation modes per unit motion amplitude, then 2 beam directions
        per unit incident amplitude).
    outgoing : (F, 2, C) complex
        The pair's far-field waves referred to y = 0: index 0 at y = +∞, 1 at y = −∞.

    """
    wave_number = single.wave_number
    frequencies = wave_number.size
    columns = N_MODES + N_BEAM_DIRECTIONS
    gap = np.exp(-2j * wave_number * half_separation_m)
    edge = np.exp(1j * wave_number * half_separation_m)
    reflection, transmission = demihull_scattering(single)
    reflection_up, reflection_down = reflection[:, 0], reflection[:, 1]
    transmission_up, transmission_down = transmission[:, 0], transmission[:, 1]

    # Sources: waves each hull sends out by its own motion, and the outer incident waves.
    radiated = _radiated_waves(single, motion)
    outer_starboard = np.zeros((frequencies, columns), dtype=complex)
    outer_port = np.zeros((frequencies, columns), dtype=complex)
    outer_starboard[:, N_MODES + 0] = edge
    outer_port[:, N_MODES + 1] = edge

    # Waves leaving into the gap: starboard hull towards +y, port hull towards −y.
    source_starboard = transmission_up[:, None] * outer_starboard + radiated[:, 0, 0]
    source_port = transmission_down[:, None] * outer_port + radiated[:, 1, 1]
    denominator = (1.0 - reflection_up * reflection_down * gap ** 2)[:, None]
    into_gap_starboard = (source_starboard
                          + reflection_down[:, None] * gap[:, None] * source_port) / denominator
    into_gap_port = (source_port
                     + reflection_up[:, None] * gap[:, None] * source_starboard) / denominator

    incoming = np.zeros((frequencies, N_TWIN_HULLS, 2, columns), dtype=complex)
    incoming[:, 0, 0] = outer_starboard
    incoming[:, 0, 1] = gap[:, None] * into_gap_port
    incoming[:, 1, 0] = gap[:, None] * into_gap_starboard
    incoming[:, 1, 1] = outer_port

    leaving_starboard = (reflection_up[:, None] * incoming[:, 0, 0]
                         + transmission_down[:, None] * incoming[:, 0, 1] + radiated[:, 0, 1])
    leaving_port = (transmission_up[:, None] * incoming[:, 1, 0]
                    + reflection_down[:, None] * incoming[:, 1, 1] + radiated[:, 1, 0])
    outgoing = np.stack((leaving_port, leaving_starboard), axis=1) * edge[:, None, None]
    return incoming, outgoing


def _radiated_waves(single, motion):
    """
    Return the waves each hull radiates by its own motion, (F, H, 2, C) complex.

    Index 2 is the side: 0 towards +y, 1 towards −y, local phase at the hull centre; only
    the radiation columns are non-zero.
    """
    frequencies = single.omega.size
    radiated = np.zeros((frequencies, N_TWIN_HULLS, 2, N_MODES + N_BEAM_DIRECTIONS),
                        dtype=complex)
    for hull in range(N_TWIN_HULLS):
        for side in (0, 1):
            radiated[:, hull, side, :N_MODES] = (
                single.far_field_amplitude[:, :, side] @ motion[hull])
    return radiated


def _isolated_hulls(single, hull_centres_y, motion):
    """
    Return (incoming, outgoing) of two demihulls that do not see each other's waves.

    Shapes as ``_gap_interaction``. Each hull meets only the undisturbed incident wave; the
    pair's far field is the incident wave plus the superposition of the isolated hulls'
    radiated and scattered waves.
    """
    wave_number = single.wave_number
    frequencies = wave_number.size
    columns = N_MODES + N_BEAM_DIRECTIONS
    phase = _incident_phase(wave_number, hull_centres_y)
    incoming = np.zeros((frequencies, N_TWIN_HULLS, 2, columns), dtype=complex)
    incoming[:, :, 0, N_MODES + 0] = phase[:, :, 0]
    incoming[:, :, 1, N_MODES + 1] = phase[:, :, 1]
    radiated = _radiated_waves(single, motion)

    outgoing = np.zeros((frequencies, 2, columns), dtype=complex)
    outgoing[:, 0, N_MODES + 0] = 1.0  # the incident wave itself passes on
    outgoing[:, 1, N_MODES + 1] = 1.0
    reflection, transmission = demihull_scattering(single)
    reflection = reflection[:, :, None]
    scattered_transmission = transmission[:, :, None] - 1.0
    for hull, centre in enumerate(hull_centres_y):
        from_starboard, from_port = incoming[:, hull, 0], incoming[:, hull, 1]
        to_port = (scattered_transmission[:, 0] * from_starboard
                   + reflection[:, 1] * from_port + radiated[:, hull, 0])
        to_starboard = (reflection[:, 0] * from_starboard
                        + scattered_transmission[:, 1] * from_port + radiated[:, hull, 1])
        outgoing[:, 0] += np.exp(1j * wave_number * centre)[:, None] * to_port
        outgoing[:, 1] += np.exp(-1j * wave_number * centre)[:, None] * to_starboard
    return incoming, outgoing


def _assemble(single, half_separation_m, reference_point, incoming, outgoing, model):
    """
    Build the twin's SectionCoefficients from the waves each demihull meets.

    Every force on hull h is its isolated-hull response: its own radiation impedance for
    its local motion plus its exciting force for each arriving wave. The panel potentials
    follow the same superposition; integrated, they give these forces up to the single
    solve's own energy and Haskind errors (the forces use its far field, as the paper).
    """
    omega, rho, gravity = single.omega, single.rho, single.gravity
    wave_number = single.wave_number
    reference_point = np.asarray(reference_point, dtype=float)
    centres = np.array([-half_separation_m, half_separation_m])
    motion = hull_motion_matrices(centres, reference_point[0])

    # The paper's method: damping and exciting forces of the isolated demihull from its
    # far-field waves (a_j, ε_j), added mass from its solve.
    impedance = (omega[:, None, None] ** 2 * single.added_mass
                 - 1j * omega[:, None, None] * far_field_damping(
                     single.far_field_amplitude, omega, rho, gravity))
    single_force = haskind_exciting_force(single.far_field_amplitude, wave_number, rho, gravity)
    hull_force = np.einsum('fid,fhdc->fhic', single_force, incoming)
    hull_force[..., :N_MODES] += np.einsum('fik,hkj->fhij', impedance, motion)
    twin_force = np.einsum('hki,fhkc->fic', motion, hull_force)

    radiation_force = twin_force[..., :N_MODES]
    far_field = np.transpose(outgoing[:, :, :N_MODES], (0, 2, 1))
    exciting = twin_force[..., N_MODES:]
    incident_phase = _incident_phase(wave_number, centres)
    froude_krylov = np.einsum(
        'hki,fkd,fhd->fid', motion, single.froude_krylov_force, incident_phase)
    scattering = outgoing[:, :, N_MODES:]
    reflection = np.stack((scattering[:, 1, 0], scattering[:, 0, 1]), axis=-1)
    transmission = np.stack((scattering[:, 0, 0], scattering[:, 1, 1]), axis=-1)

    local_incident = incident_wave_potential(single.panel_midpoints, omega, gravity)
    local_total = local_incident + single.diffraction_potential
    arriving = np.einsum('fnd,fhdc->fhnc', local_total, incoming)
    radiation_potential = (np.einsum('fnk,hkj->fhnj', single.radiation_potential, motion)
                           + arriving[..., :N_MODES] / (1j * omega[:, None, None, None]))
    panels = _twin_panels(single, centres)
    twin_incident = incident_wave_potential(panels['panel_midpoints'], omega, gravity)
    count = single.panel_lengths.size
    frequencies = omega.size
    diffraction_potential = (arriving[..., N_MODES:].reshape(frequencies, 2 * count, 2)
                             - twin_incident)

    return SectionCoefficients(
        omega=omega, rho=rho, gravity=gravity, reference_point=reference_point,
        added_mass=radiation_force.real / omega[:, None, None] ** 2,
        damping=-radiation_force.imag / omega[:, None, None],
        far_field_amplitude=far_field,
        exciting_force=exciting,
        exciting_force_haskind=haskind_exciting_force(far_field, wave_number, rho, gravity),
        froude_krylov_force=froude_krylov,
        reflection=reflection, transmission=transmission,
        hull_added_mass=hull_force[..., :N_MODES].real / omega[:, None, None, None] ** 2,
        hull_damping=-hull_force[..., :N_MODES].imag / omega[:, None, None, None],
        hull_exciting_force=hull_force[..., N_MODES:],
        hull_centres_y=centres,
        radiation_potential=radiation_potential.reshape(frequencies, 2 * count, N_MODES),
        diffraction_potential=diffraction_potential,
        model=model,
        **panels)


def wave_interaction_coefficients(single, half_separation_m, reference_point=(0.0, 0.0)):
    """
    Return the twin section by Ohkusu's wave-interaction method from the single demihull.

    Parameters
    ----------
    single : SectionCoefficients
        The isolated demihull solved with roll about (0, z_r), z_r = reference_point[1].
    half_separation_m : float
        P [m], demihull centres at y = ∓P.
    reference_point : (2,) float
        (y_r, z_r) [m] of the twin's roll axis.

    Returns
    -------
    SectionCoefficients
        ``model == 'ohkusu'``.

    """
    motion = hull_motion_matrices((-half_separation_m, half_separation_m), reference_point[0])
    incoming, outgoing = _gap_interaction(single, half_separation_m, motion)
    return _assemble(single, half_separation_m, reference_point, incoming, outgoing, 'ohkusu')


def isolated_hulls_coefficients(single, half_separation_m, reference_point=(0.0, 0.0)):
    """
    Return the twin section as two non-interacting demihulls (the ``none`` model).

    Parameters and returns as ``wave_interaction_coefficients`` (``model == 'none'``).
    """
    centres = (-half_separation_m, half_separation_m)
    motion = hull_motion_matrices(centres, reference_point[0])
    incoming, outgoing = _isolated_hulls(single, centres, motion)
    return _assemble(single, half_separation_m, reference_point, incoming, outgoing, 'none')


def section_coefficients(demihull, half_separation_m, omega, model='exact', *,
                         rho=RHO_FRESH_WATER_KG_M3, gravity=GRAVITY_M_S2,
                         reference_point=(0.0, 0.0), panels_per_demihull=None,
                         irregular_frequency_method=DEFAULT_IRREGULAR_FREQUENCY_METHOD):
    """
    Return the 2D coefficients of a single or twin section with the chosen interaction.

    Parameters
    ----------
    demihull : twinhull_ros.hull.sections.DemihullContour
        One demihull about its own centre plane.
    half_separation_m : float or None
        P [m] (centres at y = ∓P); None for the single demihull (every model then gives
        the same single-hull solve, ``model == 'single'``).
    omega : (F,) float
        Circular frequencies [rad/s], ascending, > 0.
    model : str
        One of ``INTERACTION_MODELS``.
    rho, gravity : float
        [kg/m³], [m/s²].
    reference_point : (2,) float
        (y_r, z_r) [m] of the roll axis and of all moments.
    panels_per_demihull : int or None
        Panel count per demihull (None: the solver's default).
    irregular_frequency_method : str
        How the exact solver removes irregular frequencies
        (``section_solver.IRREGULAR_FREQUENCY_METHODS``, default ``'auto'``;
        docs/theory_hydro.md): for ``model='exact'`` in the twin solve, for ``'ohkusu'``
        and ``'none'`` in the single-demihull solve they build on.

    Returns
    -------
    SectionCoefficients
        Every field filled, as documented in ``hydro.coefficients``.

    """
    validate_model(model)
    validate_irregular_frequency_method(irregular_frequency_method)
    reference_point = np.asarray(reference_point, dtype=float)
    if reference_point.shape != (2,) or not np.all(np.isfinite(reference_point)):
        raise ValueError(f'reference_point must be two finite numbers, got {reference_point}')
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if half_separation_m is not None:
        half_separation_m = float(half_separation_m)
        if not np.isfinite(half_separation_m) or half_separation_m <= demihull.half_breadth_m:
            raise ValueError(
                f'half_separation_m must exceed the demihull half breadth '
                f'{demihull.half_breadth_m} m (the demihulls would overlap), '
                f'got {half_separation_m}')
    if half_separation_m is None or model == 'exact':
        return cached_solve(
            demihull, omega, half_separation_m=half_separation_m, rho=rho, gravity=gravity,
            reference_point=reference_point, panels_per_demihull=panels_per_demihull,
            irregular_frequency_method=irregular_frequency_method)
    single = single_demihull_coefficients(
        demihull, omega, rho=rho, gravity=gravity, roll_axis_z_m=reference_point[1],
        panels_per_demihull=panels_per_demihull,
        irregular_frequency_method=irregular_frequency_method)
    if model == 'ohkusu':
        return wave_interaction_coefficients(single, half_separation_m, reference_point)
    return isolated_hulls_coefficients(single, half_separation_m, reference_point)
