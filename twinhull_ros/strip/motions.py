# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Ship motions by strip theory at any heading and speed (Salvesen–Tuck–Faltinsen 1970).

Theory, conventions and the low-frequency treatment: ``docs/theory_strip.md``. In short:
body axes at O (midship, centre plane, calm waterline), time factor e^{+iω_e t}, motions
η = (sway, heave, roll, pitch, yaw) at O solved from

    [−ω_e² (M + 𝒯) + C + iω_e B_v] η = F,

with 𝒯 = Σ_stations w (P + cP′)ᵀ T(x) (P − cP′), c = U / (iω_e), T = A + B/(iω_e) the
section's complex added mass at the encounter frequency and P(x) the map from η to the
section's (sway, heave, roll): this is exactly STF's speed-dependent coefficients
(A35 = −∫x a33 − U B33/ω², ...; see ``stf_heave_pitch_coefficients``). Exciting forces:
Froude–Krylov by pressure integration of the oblique incident wave over each section's
panels, diffraction by STF's Green-identity approximation from the section radiation
potentials. Surge is neglected (G is taken free of surge: pitch inertia about G).
Responses are reported at G.

Shapes: ``U`` speeds, ``B`` headings, ``W`` wave frequencies, ``C`` = U·B·W cases.
"""

from dataclasses import dataclass

import numpy as np

from twinhull_ros.hydro.coefficients import TOWARDS_PORT
from twinhull_ros.hydro.section_solver import (
    LID_ROWS, single_threaded_blas, validate_irregular_frequency_method)
from twinhull_ros.responses import LOAD_NAMES, MOTION_NAMES
from twinhull_ros.strip import section_table

SWAY, HEAVE, ROLL, PITCH, YAW = range(5)
"""Indices of the rigid-body motions in η (at O) and in ``MOTION_NAMES`` (at G)."""

N_MOTIONS = 5
"""Sway, heave, roll, pitch, yaw."""

LOW_ENCOUNTER_FREQUENCY_FACTOR = 0.5
"""|ω_e| is held at least at min(ω, this · sqrt(g/L)): the low-frequency treatment."""

SECTION_MAP = np.array([[1, 0, 0, 0, 0], [0, 1, 0, 0, 0], [0, 0, 1, 0, 0]], dtype=float)
"""P0: (sway, heave, roll) of a section from η, the part independent of x."""

SECTION_MAP_X = np.array([[0, 0, 0, 0, 1], [0, 0, 0, -1, 0], [0, 0, 0, 0, 0]], dtype=float)
"""P1: the part proportional to x (yaw moves a section sideways, bow-down pitch lowers it)."""

STRIP_FIELDS = ('complex_added_mass', 'hull_complex_added_mass', 'total_diffraction_rows',
                'hull_diffraction_rows')
"""Table fields the general strip theory interpolates."""

STRIP_IRREGULAR_FREQUENCY_METHOD = LID_ROWS
"""
Irregular-frequency method of the section tables unless the vessel file names one.

Not the section solver's ``'auto'``: that one resolves every sharp gap resonance of a twin
section, and the fine end stations of a catamaran (narrow demihulls, a wide gap) have
resonances narrower than the frequency grids of the tables and databases (one table point,
K T step 0.02, can sit on a peak 500 times its neighbours). Sampled at grid points they
make the spectral statistics depend on where each spike lands: for TW1 the
pitch-connecting moment's significant value changed by up to 250 % between 48 and 96
panels in seas of T_p >= 1.5 s, against 11 % with the lid rows, whose least squares damp
those resonances (docs/theory_strip.md, "Gap resonances of the end stations"). A vessel
file can ask for ``'auto'`` (``hydrodynamics.irregular_frequency_method``).
"""

_TABLE_CACHE = {}
_TABLE_CACHE_SIZE = 32


@dataclass(frozen=True)
class StripModel:
    """
    Station data of a vessel for strip theory (independent of frequency).

    Attributes
    ----------
    vessel : hull.vessel.Vessel
    stations_m : (S,) float
        Station x [m].
    weights_m : (S,) float
        Trapezoid weights [m].
    shape_index : (S,) int
        Index into ``contours`` of each station's shape, −1 for a vanishing section.
    contours : list of DemihullContour
        One per distinct station shape.
    section_area_m2, section_first_moment_m3, waterline_half_breadth_m : (S,) float
        Of ONE demihull: area, ∫z dA (< 0), waterline half breadth.
    mass_per_length : (S,) float
        Whole-ship mass per unit length [kg/m] (buoyancy-shaped, fitted to m, x_G, k_yy).
    mass_matrix, restoring : (5, 5) float
        Rigid-body mass matrix at O and hydrostatic restoring (station quadrature).

    """

    vessel: object
    stations_m: np.ndarray
    weights_m: np.ndarray
    shape_index: np.ndarray
    contours: list
    section_area_m2: np.ndarray
    section_first_moment_m3: np.ndarray
    waterline_half_breadth_m: np.ndarray
    mass_per_length: np.ndarray
    mass_matrix: np.ndarray
    restoring: np.ndarray


def strip_model(vessel):
    """Build the ``StripModel`` of a ``hull.vessel.Vessel`` (ValueError if inconsistent)."""
    x = np.asarray(vessel.stations_m, dtype=float)
    weights = trapezoid_weights(x)
    form = vessel.hull_form
    area, first_moment, half_breadth = form.section_properties(x)
    keys, contours, shape_index = {}, [], np.full(x.size, -1)
    for station, position in enumerate(x):
        if half_breadth[station] <= 0.0:
            continue
        key = form.station_key(position)
        if key not in keys:
            keys[key] = len(contours)
            contours.append(form.contour(position))
        shape_index[station] = keys[key]
    mass_per_length = _mass_distribution(vessel, x, weights, area)
    model = StripModel(
        vessel=vessel, stations_m=x, weights_m=weights, shape_index=shape_index,
        contours=contours, section_area_m2=area, section_first_moment_m3=first_moment,
        waterline_half_breadth_m=half_breadth, mass_per_length=mass_per_length,
        mass_matrix=rigid_body_mass_matrix(vessel), restoring=np.zeros((5, 5)))
    object.__setattr__(model, 'restoring', station_restoring(model))
    return model


def trapezoid_weights(x):
    """Trapezoid weights (S,) [m] of stations x (S,) ascending."""
    weights = np.zeros_like(x)
    steps = np.diff(x)
    if np.any(steps <= 0.0):
        raise ValueError('stations must be strictly ascending')
    weights[:-1] += 0.5 * steps
    weights[1:] += 0.5 * steps
    return weights


def _mass_distribution(vessel, x, weights, area):
    """Mass per length m(x) = ρ S_total(x) (a + b x + c x²) with Σ w m = m, x_G and k_yy."""
    buoyancy = vessel.rho * area * vessel.number_of_demihulls
    x_g = vessel.centre_of_gravity[0]
    k_yy = vessel.radii_of_gyration_m[1]
    powers = np.stack([np.ones_like(x), x, x ** 2])
    moments = np.array([[np.sum(weights * buoyancy * p * q) for q in powers] for p in powers])
    target = vessel.mass_kg * np.array([1.0, x_g, k_yy ** 2 + x_g ** 2])
    coefficients = np.linalg.solve(moments, target)
    mass = buoyancy * (coefficients @ powers)
    if np.any(mass < 0.0):
        raise ValueError(
            f'pitch radius of gyration {k_yy} m cannot be reached with a mass distribution '
            'shaped like the buoyancy (negative mass per length at some station)')
    return mass


def rigid_body_mass_matrix(vessel):
    """Mass matrix (5, 5) at O for η = (sway, heave, roll, pitch, yaw), G free of surge."""
    m = vessel.mass_kg
    x_g, _, z_g = vessel.centre_of_gravity
    k_xx, k_yy, k_zz = vessel.radii_of_gyration_m
    mass = np.zeros((5, 5))
    mass[SWAY, SWAY] = mass[HEAVE, HEAVE] = m
    mass[SWAY, ROLL] = mass[ROLL, SWAY] = -m * z_g
    mass[SWAY, YAW] = mass[YAW, SWAY] = m * x_g
    mass[HEAVE, PITCH] = mass[PITCH, HEAVE] = -m * x_g
    mass[ROLL, ROLL] = m * (k_xx ** 2 + z_g ** 2)
    mass[PITCH, PITCH] = m * (k_yy ** 2 + x_g ** 2)
    mass[YAW, YAW] = m * (k_zz ** 2 + x_g ** 2)
    return mass


def station_restoring(model):
    """Restoring matrix (5, 5) at O by the same station quadrature as the hydrodynamics."""
    vessel = model.vessel
    rho_g = vessel.rho * vessel.gravity
    x, w = model.stations_m, model.weights_m
    count = vessel.number_of_demihulls
    breadth = 2.0 * model.waterline_half_breadth_m * count
    own = count * 2.0 * model.waterline_half_breadth_m ** 3 / 3.0
    spread = 2.0 * model.waterline_half_breadth_m * np.sum(vessel.hull_centres_y ** 2)
    first_moment = count * model.section_first_moment_m3
    z_g = vessel.centre_of_gravity[2]
    weight_moment = vessel.mass_kg * vessel.gravity * z_g
    restoring = np.zeros((5, 5))
    restoring[HEAVE, HEAVE] = rho_g * np.sum(w * breadth)
    restoring[HEAVE, PITCH] = restoring[PITCH, HEAVE] = -rho_g * np.sum(w * breadth * x)
    restoring[ROLL, ROLL] = rho_g * np.sum(w * (own + spread + first_moment)) - weight_moment
    restoring[PITCH, PITCH] = rho_g * np.sum(w * (breadth * x ** 2 + first_moment)) \
        - weight_moment
    return restoring


def encounter_frequency(wave_frequency, heading, speed, gravity):
    """ω_e = ω − k U cos β [rad/s], broadcast over the inputs (k = ω²/g, deep water)."""
    omega = np.asarray(wave_frequency, dtype=float)
    return omega - omega ** 2 / gravity * np.asarray(speed) * np.cos(heading)


def effective_encounter_frequency(wave_frequency, encounter, length_m, gravity):
    """
    Return the encounter frequency used in the equations (the low-frequency treatment).

    |ω_e| is held at least at min(ω, LOW_ENCOUNTER_FREQUENCY_FACTOR·sqrt(g/L)) with its sign
    kept (ω_e = 0 counts as positive). At zero speed ω_e = ω is never changed; in following
    seas the horizontal modes, which have no restoring, stay bounded where ω_e → 0.
    """
    floor = np.minimum(wave_frequency,
                       LOW_ENCOUNTER_FREQUENCY_FACTOR * np.sqrt(gravity / length_m))
    sign = np.where(encounter < 0.0, -1.0, 1.0)
    return sign * np.maximum(np.abs(encounter), floor)


def section_options(vessel):
    """
    Return the section solver options of ``vessel``: (panels or None, method name).

    The method is the vessel file's ``hydrodynamics.irregular_frequency_method`` or
    ``STRIP_IRREGULAR_FREQUENCY_METHOD``; ValueError naming the valid methods otherwise.
    """
    method = vessel.irregular_frequency_method
    if method is None:
        method = STRIP_IRREGULAR_FREQUENCY_METHOD
    try:
        validate_irregular_frequency_method(method)
    except ValueError as error:
        raise ValueError(f'vessel {vessel.name}: hydrodynamics.{error}') from None
    return vessel.panels_per_demihull, method


def section_tables(model, omega_grid, interaction_model, progress=None):
    """Return one ``SectionTable`` per distinct station shape on ``omega_grid`` (cached)."""
    from twinhull_ros.hydro.interaction import section_coefficients
    vessel = model.vessel
    panels, method = section_options(vessel)
    tables = []
    for index, contour in enumerate(model.contours):
        key = (interaction_model, vessel.half_separation_m, vessel.rho, vessel.gravity,
               contour.half_points.tobytes(), omega_grid.tobytes(), panels, method)
        table = _TABLE_CACHE.get(key)
        if table is None:
            coefficients = section_coefficients(
                contour, vessel.half_separation_m, omega_grid, interaction_model,
                rho=vessel.rho, gravity=vessel.gravity, panels_per_demihull=panels,
                irregular_frequency_method=method)
            table = section_table.build_table(coefficients)
            if len(_TABLE_CACHE) >= _TABLE_CACHE_SIZE:
                _TABLE_CACHE.pop(next(iter(_TABLE_CACHE)))
            _TABLE_CACHE[key] = table
        tables.append(table)
        if progress is not None:
            progress(0.8 * (index + 1) / len(model.contours),
                     f'section {index + 1}/{len(model.contours)}: {omega_grid.size} frequencies')
    return tables


@dataclass
class Cases:
    """Flattened (speed, heading, wave frequency) cases, C of them; arrays (C,)."""

    omega: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    wave_number: np.ndarray
    omega_e: np.ndarray

    @property
    def speed_factor(self):
        """Return the factor c = U / (iω_e) [m] of the STF speed terms, (C,)."""
        return self.speed / (1j * self.omega_e)


def make_cases(vessel, wave_frequency, heading, speed):
    """Flatten the grids (U, B, W) into ``Cases`` (C = U·B·W, W fastest)."""
    omega = _validated(wave_frequency, 'wave_frequency', positive=True)
    beta = _validated(heading, 'heading')
    speed = _validated(speed, 'speed')
    if np.any(speed < 0.0):
        raise ValueError('speed must be >= 0')
    u, b, w = np.meshgrid(speed, beta, omega, indexing='ij')
    u, b, w = u.ravel(), b.ravel(), w.ravel()
    gravity = vessel.gravity
    encounter = encounter_frequency(w, b, u, gravity)
    omega_e = effective_encounter_frequency(w, encounter, vessel.length_m, gravity)
    return Cases(omega=w, heading=b, speed=u, wave_number=w ** 2 / gravity, omega_e=omega_e)


def _validated(values, name, positive=False):
    array = np.atleast_1d(np.asarray(values, dtype=float))
    if array.ndim != 1 or array.size == 0 or not np.all(np.isfinite(array)):
        raise ValueError(f'{name} must be a non-empty 1-D array of finite numbers')
    if positive and np.any(array <= 0.0):
        raise ValueError(f'{name} must be > 0')
    return array


@dataclass
class SectionForces:
    """
    Per distinct shape and case: what the equations and the loads need.

    Attributes (u distinct shapes)
    ------------------------------
    complex_added_mass : (u, C, 3, 3) complex
    hull_complex_added_mass : (u, C, H, 3, 3) complex
    froude_krylov : (u, C, 3) complex
        Per unit wave amplitude, phase at the section's own x = 0 (multiply by e^{−ikx cos β}).
    diffraction : (u, C, 3) complex
    hull_froude_krylov, hull_diffraction : (u, C, H, 3) complex

    """

    complex_added_mass: np.ndarray
    hull_complex_added_mass: np.ndarray
    froude_krylov: np.ndarray
    diffraction: np.ndarray
    hull_froude_krylov: np.ndarray
    hull_diffraction: np.ndarray


def section_forces(tables, cases, rho, gravity):
    """Interpolate the tables at ω_e and integrate the oblique incident wave per shape."""
    fields = {name: [] for name in SectionForces.__dataclass_fields__}
    k = cases.wave_number[:, None]
    sin_beta = np.sin(cases.heading)[:, None]
    for table in tables:
        values = table.at(cases.omega_e, STRIP_FIELDS[:2])
        y, z = table.panel_midpoints[:, 0], table.panel_midpoints[:, 1]
        n_y, n_z = table.panel_normals[:, 0], table.panel_normals[:, 1]
        roll = y * n_z - z * n_y
        normals = np.stack([n_y, n_z, roll], axis=-1) * table.panel_lengths[:, None]
        hull = section_table.hull_normals(table.panel_midpoints, table.panel_normals,
                                          table.panel_hull, table.hull_centres_y)
        hull = hull * table.panel_lengths[None, :, None]
        wave = np.exp(k * z[None, :] - 1j * k * sin_beta * y[None, :])
        # Normal velocity of the scattered field: minus that of the incident potential.
        potential = (1j * gravity / cases.omega)[:, None] * wave
        velocity = -k * potential * (n_z[None, :] - 1j * sin_beta * n_y[None, :])
        fields['complex_added_mass'].append(values['complex_added_mass'])
        fields['hull_complex_added_mass'].append(values['hull_complex_added_mass'])
        fields['froude_krylov'].append(-rho * gravity * wave @ normals)
        hull_matrix = np.moveaxis(hull, 1, 0).reshape(hull.shape[1], -1)
        fields['hull_froude_krylov'].append(
            (-rho * gravity * wave @ hull_matrix).reshape(wave.shape[0], *hull.shape[::2]))
        pressure = (1j * cases.omega_e)[:, None]
        velocity = pressure * velocity
        fields['diffraction'].append(
            table.contract('total_diffraction_rows', cases.omega_e, velocity))
        fields['hull_diffraction'].append(
            table.contract('hull_diffraction_rows', cases.omega_e, velocity))
    return SectionForces(**{name: np.array(value) for name, value in fields.items()})


def station_phase(model, cases):
    """e^{−i k x cos β} (C, S) of every station."""
    return np.exp(-1j * cases.wave_number[:, None] * model.stations_m[None, :]
                  * np.cos(cases.heading)[:, None])


def longitudinal_froude_krylov(model, cases):
    """
    Couple per length μ (C, S, H) [N·m/m per m] from the surge pressure, surge-free G.

    Strip theory drops n_x; here the longitudinal Froude–Krylov force per length
    f_x = −∂p/∂x integrated over each demihull's section area (p taken at the section's
    centroid) is kept, and G is free in surge (surge radiation and diffraction neglected):
    the surge d'Alembert force of the mass at z_G balances the total f_x. The resulting
    couple about the transverse axis, μ = f_x z_c − (m_h(x)/m) F_x z_G per demihull, makes the
    pitch follow the wave slope exactly in long waves (pitch/(Kζa) → 1).
    """
    vessel = model.vessel
    area = model.section_area_m2
    centroid = np.divide(model.section_first_moment_m3, area, out=np.zeros_like(area),
                         where=area > 0.0)
    k = cases.wave_number[:, None, None]
    cos_beta = np.cos(cases.heading)[:, None, None]
    sin_beta = np.sin(cases.heading)[:, None, None]
    centres = vessel.hull_centres_y[None, None, :]
    phase = station_phase(model, cases)[..., None]
    pressure = (vessel.rho * vessel.gravity * np.exp(k * centroid[None, :, None]
                                                     - 1j * k * sin_beta * centres) * phase)
    force_x = 1j * k * cos_beta * pressure * area[None, :, None]
    total_x = np.einsum('csh,s->c', force_x, model.weights_m)
    share = (model.mass_per_length / vessel.number_of_demihulls / vessel.mass_kg)
    z_g = vessel.centre_of_gravity[2]
    return (force_x * centroid[None, :, None]
            - share[None, :, None] * total_x[:, None, None] * z_g)


def assemble(model, forces, cases):
    """Return the system matrix (C, 5, 5) and exciting force (C, 5) of the motions at O."""
    c = cases.speed_factor
    omega_e = cases.omega_e
    phase = station_phase(model, cases)
    weights = model.weights_m
    x = model.stations_m
    p0, p1 = SECTION_MAP, SECTION_MAP_X
    # Σ_shapes m_p T_shape first (p = 0, 1, 2: ∫x^p over the shape's stations), then the
    # maps P0, P1 once: the same sum as per shape, with a few (C, 3, 3) arrays only.
    moments = np.zeros((3, cases.omega.size, 3, 3), dtype=complex)
    force = np.zeros((cases.omega.size, N_MOTIONS), dtype=complex)
    local_force = np.zeros((2, cases.omega.size, 3), dtype=complex)
    for shape in range(len(model.contours)):
        mask = model.shape_index == shape
        t = forces.complex_added_mass[shape]
        for power in range(3):
            moments[power] += np.sum(weights[mask] * x[mask] ** power) * t
        e0 = phase[:, mask] @ weights[mask]
        e1 = phase[:, mask] @ (weights[mask] * x[mask])
        fk = forces.froude_krylov[shape]
        dif = forces.diffraction[shape]
        local_force[0] += (fk + dif) * e0[:, None]
        local_force[1] += fk * e1[:, None] + dif * (e1 + c * e0)[:, None]
    cc = c[:, None, None]
    t0, t1, t2 = moments
    total = (_mapped(p0, t0, p0) + _mapped(p0, t1 - cc * t0, p1)
             + _mapped(p1, t1 + cc * t0, p0) + _mapped(p1, t2 - cc ** 2 * t0, p1))
    force += local_force[0] @ p0 + local_force[1] @ p1
    force[:, PITCH] += np.einsum('csh,s->c', longitudinal_froude_krylov(model, cases), weights)
    system = (-omega_e[:, None, None] ** 2 * (model.mass_matrix + total) + model.restoring)
    system[:, ROLL, ROLL] += 1j * omega_e * viscous_roll_damping(model, total, omega_e)
    return system, force


def _mapped(left, matrix, right):
    """Return leftᵀ · matrix · right for a batch matrix (C, 3, 3) and maps (3, 5)."""
    inner = (matrix.reshape(-1, 3) @ right).reshape(matrix.shape[0], 3, -1)
    return np.einsum('ki,ckj->cij', left, inner)


def viscous_roll_damping(model, total, omega_e):
    """
    Extra linear roll damping B_v (C,) [N·m·s/rad]: a fraction of critical.

    B_v = 2 ζ_v sqrt(C44 (I44 + A44(ω_e))) with A44 the strip-integrated roll added mass at
    the encounter frequency; zero when ζ_v = 0 or the roll restoring is not positive.
    """
    fraction = model.vessel.viscous_roll_damping_fraction
    c44 = model.restoring[ROLL, ROLL]
    if fraction == 0.0 or c44 <= 0.0:
        return np.zeros(omega_e.shape)
    inertia = model.mass_matrix[ROLL, ROLL] + np.real(total[:, ROLL, ROLL])
    return 2.0 * fraction * np.sqrt(c44 * np.clip(inertia, 0.0, None))


def motions_at_g(eta, centre_of_gravity):
    """Motions (…, 5) at O → at G = (x_G, 0, z_G): sway_G = η2 − z_G η4 + x_G η6, ..."""
    x_g, _, z_g = centre_of_gravity
    result = eta.copy()
    result[..., SWAY] = eta[..., SWAY] - z_g * eta[..., ROLL] + x_g * eta[..., YAW]
    result[..., HEAVE] = eta[..., HEAVE] - x_g * eta[..., PITCH]
    return result


def solve_cases(vessel, wave_frequency, heading, speed, model='exact', progress=None,
                strip=None):
    """Solve the motions of every case; return (strip model, cases, forces, η at O (C, 5))."""
    strip = strip if strip is not None else strip_model(vessel)
    cases = make_cases(vessel, wave_frequency, heading, speed)
    grid = section_table.encounter_frequency_grid(cases.omega_e, vessel.draft_m, vessel.gravity,
                                                  exact_omega=cases.omega)
    tables = section_tables(strip, grid, model, progress)
    forces = section_forces(tables, cases, vessel.rho, vessel.gravity)
    system, force = assemble(strip, forces, cases)
    eta = np.linalg.solve(system, force[..., None])[..., 0]
    return strip, cases, forces, eta


def compute_responses(vessel, wave_frequency, heading, speed, *, model='exact', progress=None):
    """
    Complex RAOs of motions at G and loads over (speed, heading, wave frequency).

    Parameters
    ----------
    vessel : hull.vessel.Vessel
        The vessel (``hull.vessel.load_vessel``).
    wave_frequency : (W,) float
        Wave (absolute) frequencies ω [rad/s], > 0.
    heading : (B,) float
        Wave headings β [rad], any values (180° head seas, 90° waves from starboard).
    speed : (U,) float
        Ship speeds [m/s], >= 0.
    model : str
        Interaction model 'exact', 'ohkusu' or 'none' (ignored for a single hull).
    progress : callable(fraction, message), optional
        Called now and then while the tables and cases are computed.

    Returns
    -------
    rao : (U, B, R, W) complex
        Per unit wave amplitude, phase relative to the crest at O; units of
        ``rao.database.RESPONSE_UNITS``.
    response_names : tuple of str
        ``MOTION_NAMES + LOAD_NAMES``.

    """
    from twinhull_ros.strip import loads
    wave_frequency = _validated(wave_frequency, 'wave_frequency', positive=True)
    heading = _validated(heading, 'heading')
    speed = _validated(speed, 'speed')
    # Small matrices throughout: BLAS threads only contend (hydro.section_solver).
    with single_threaded_blas():
        strip, cases, forces, eta = solve_cases(vessel, wave_frequency, heading, speed,
                                                model, progress)
        if progress is not None:
            progress(0.9, f'{cases.omega.size} cases solved; loads')
        at_g = motions_at_g(eta, vessel.centre_of_gravity)
        shear, bending = loads.vertical_loads(strip, forces, cases, eta)
        bridge = loads.bridge_loads(strip, forces, cases, eta)
    columns = [at_g[:, index] for index in range(N_MOTIONS)]
    columns += [bending, shear, bridge['split_force'], bridge['split_moment'],
                bridge['pitch_connecting_moment']]
    shape = (speed.size, heading.size, wave_frequency.size)
    rao = np.stack([column.reshape(shape) for column in columns], axis=2)
    if progress is not None:
        progress(1.0, 'responses done')
    return rao, MOTION_NAMES + LOAD_NAMES


def stf_heave_pitch_coefficients(model, complex_added_mass, omega_e, speed):
    """
    STF (1970) heave–pitch added mass and damping written out, for checks (C,).

    Returns dict of A33, B33, A35, B35, A53, B53, A55, B55 from the sections' a33, b33:
    A35 = −∫x a33 − U B33/ω², B35 = −∫x b33 + U A33, A53 = −∫x a33 + U B33/ω²,
    B53 = −∫x b33 − U A33, A55 = ∫x² a33 + U² A33/ω², B55 = ∫x² b33 + U² B33/ω².
    """
    x, w = model.stations_m, model.weights_m
    a = np.zeros((omega_e.size, x.size))
    b = np.zeros((omega_e.size, x.size))
    for station, shape in enumerate(model.shape_index):
        if shape < 0:
            continue
        t = complex_added_mass[shape][:, 1, 1]
        a[:, station] = t.real
        b[:, station] = -omega_e * t.imag
    a33, b33 = a @ w, b @ w
    ax, bx = a @ (w * x), b @ (w * x)
    axx, bxx = a @ (w * x ** 2), b @ (w * x ** 2)
    u, om2 = speed, omega_e ** 2
    return {
        'A33': a33, 'B33': b33,
        'A35': -ax - u * b33 / om2, 'B35': -bx + u * a33,
        'A53': -ax + u * b33 / om2, 'B53': -bx - u * a33,
        'A55': axx + u ** 2 * a33 / om2, 'B55': bxx + u ** 2 * b33 / om2,
    }


def beam_sea_motions(vessel, wave_frequency, model='exact', sway_point_above_g_m=None):
    """
    Beam-sea (β = 90°, zero speed) sway, heave, roll as the paper's eq. (10)–(13).

    Section added mass and damping about O integrated over the length (3 × 3), exciting
    forces from the Haskind relation (paper eq. 10: iρg/K Ā_j e^{iε_j}); the paper's
    transfer of the roll axis to G is the rigid-body transformation used here.

    Returns
    -------
    dict of (W,) complex
        'sway' at G, 'sway_at_point' (at ``sway_point_above_g_m`` above G, default the
        vessel's ``sway_point_above_g_m``), 'heave', 'roll' [m/m, rad/m].

    """
    omega = _validated(wave_frequency, 'wave_frequency', positive=True)
    strip = strip_model(vessel)
    grid = section_table.encounter_frequency_grid(omega, vessel.draft_m, vessel.gravity)
    tables = section_tables(strip, grid, model)
    modes = [SWAY, HEAVE, ROLL]
    total = np.zeros((omega.size, 3, 3), dtype=complex)
    force = np.zeros((omega.size, 3), dtype=complex)
    for shape, table in enumerate(tables):
        weight = np.sum(strip.weights_m[strip.shape_index == shape])
        values = table.at(omega)
        total += weight * values['complex_added_mass']
        force += weight * values['haskind_force'][:, :, TOWARDS_PORT]
    mass = strip.mass_matrix[np.ix_(modes, modes)]
    restoring = strip.restoring[np.ix_(modes, modes)]
    system = -omega[:, None, None] ** 2 * (mass + total) + restoring
    full_total = np.zeros((omega.size, 5, 5), dtype=complex)
    full_total[:, :3, :3] = total
    system[:, 2, 2] += 1j * omega * viscous_roll_damping(strip, full_total, omega)
    eta = np.linalg.solve(system, force[..., None])[..., 0]
    z_g = vessel.centre_of_gravity[2]
    height = vessel.sway_point_above_g_m if sway_point_above_g_m is None else sway_point_above_g_m
    sway_g = eta[:, 0] - z_g * eta[:, 2]
    return {'sway': sway_g, 'sway_at_point': sway_g - height * eta[:, 2],
            'heave': eta[:, 1], 'roll': eta[:, 2]}


def head_sea_motions(vessel, wave_frequency, speed, model='exact', formulation='paper'):
    """
    Head-sea heave and pitch at G, (W,) complex each, at one speed [m/s].

    ``formulation='paper'``: Ohkusu & Takaki's eq. (1)–(3) (ordinary strip theory with the
    relative-motion exciting force and the Smith factor e^{−K T/2}), converted to our axes
    (z up, pitch bow down; see docs/theory_strip.md for the signs of the printed eq. (3)).
    ``formulation='stf'``: the general STF solution at β = 180°.
    """
    omega = _validated(wave_frequency, 'wave_frequency', positive=True)
    if formulation == 'stf':
        rao, names = compute_responses(vessel, omega, [np.pi], [speed], model=model)
        return {'heave': rao[0, 0, HEAVE], 'pitch': rao[0, 0, PITCH]}
    if formulation != 'paper':
        raise ValueError(f"formulation must be 'paper' or 'stf', got {formulation!r}")
    strip = strip_model(vessel)
    cases = make_cases(vessel, omega, [np.pi], [speed])
    grid = section_table.encounter_frequency_grid(cases.omega_e, vessel.draft_m, vessel.gravity)
    tables = section_tables(strip, grid, model)
    x, w = strip.stations_m, strip.weights_m
    omega_e, k, u = cases.omega_e, cases.wave_number, float(speed)
    a = np.zeros((omega.size, x.size))
    b = np.zeros((omega.size, x.size))
    for station, shape in enumerate(strip.shape_index):
        if shape >= 0:
            t = tables[shape].at(omega_e)['complex_added_mass'][:, 1, 1]
            a[:, station], b[:, station] = t.real, -omega_e * t.imag
    rho_g = vessel.rho * vessel.gravity
    breadth = 2.0 * strip.waterline_half_breadth_m * vessel.number_of_demihulls
    smith = np.exp(-0.5 * k[:, None] * vessel.draft_m + 1j * k[:, None] * x[None, :])
    local = (rho_g * breadth[None, :] - omega[:, None] * omega_e[:, None] * a
             + 1j * omega[:, None] * b)
    heave_force = (local * smith) @ w
    pitch_moment = -((x[None, :] * local + 1j * omega[:, None] * u * a) * smith) @ w
    mass = strip.mass_matrix
    c = strip.restoring
    a33, b33 = a @ w, b @ w
    d, e = a @ (w * x), b @ (w * x) - u * a33
    g1 = c[HEAVE, PITCH] * -1.0 - u * b33
    big_a, big_b = a @ (w * x ** 2), b @ (w * x ** 2) + (u / omega_e) ** 2 * b33
    # The paper's C = −∫V² ρ S m_H dx + ρ g I_W (I_W about the centre of flotation): it
    # leaves out the ∇(z_B − z_G) part of ρ g ∇ GM_L, so pitch/(Kζa) → 1 in long waves.
    flotation_x = (breadth * x) @ w / (breadth @ w)
    inertia_w = (breadth * (x - flotation_x) ** 2) @ w
    big_c = -u ** 2 * a33 + rho_g * inertia_w
    big_d, big_e = d, b @ (w * x) + u * a33
    big_g = -c[PITCH, HEAVE]
    i_w = 1j * omega_e
    s = i_w ** 2
    system = np.zeros((omega.size, 2, 2), dtype=complex)
    system[:, 0, 0] = (mass[HEAVE, HEAVE] + a33) * s + b33 * i_w + c[HEAVE, HEAVE]
    system[:, 0, 1] = -(d * s + e * i_w + g1)
    system[:, 1, 1] = (mass[PITCH, PITCH] + big_a) * s + big_b * i_w + big_c
    system[:, 1, 0] = -(big_d * s + big_e * i_w + big_g)
    rhs = np.stack([heave_force, pitch_moment], axis=-1)
    heave, pitch = np.moveaxis(np.linalg.solve(system, rhs[..., None])[..., 0], -1, 0)
    x_g = vessel.centre_of_gravity[0]
    return {'heave': heave - x_g * pitch, 'pitch': pitch}


def heave_inertia_restoring_balance(vessel, wave_frequency, model='exact'):
    """
    −ω²(m + A33(ω)) + C33 (W,) [N/m] at zero speed: its zeros are the heave resonance points.

    The paper's definition (section 3.2): a resonance point is a frequency where the sum
    of inertia and restoring force of a heaving ship vanishes.
    """
    omega = _validated(wave_frequency, 'wave_frequency', positive=True)
    strip = strip_model(vessel)
    grid = section_table.encounter_frequency_grid(omega, vessel.draft_m, vessel.gravity)
    tables = section_tables(strip, grid, model)
    added = np.zeros(omega.size)
    for shape, table in enumerate(tables):
        weight = np.sum(strip.weights_m[strip.shape_index == shape])
        added += weight * table.at(omega, ('complex_added_mass',))['complex_added_mass'][
            :, HEAVE, HEAVE].real
    return -omega ** 2 * (strip.mass_matrix[HEAVE, HEAVE] + added) + strip.restoring[HEAVE, HEAVE]
