# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
Exact 2D radiation and diffraction of one demihull section or a twin section.

Method (docs/theory_hydro.md): Green's identity for the potential, constant on each
straight panel of the wetted contour(s), with the deep-water free-surface Green function
of ``hydro.green`` (time factor e^{+iωt}). Irregular frequencies are removed by one of
two extended methods, both with a lid on the interior free surface inside each
demihull's waterline (``'auto'``, below, combines them):

- ``'lid_rows'``: Green's identity is written at points of the lid too, where the
  exterior representation must vanish (the extended boundary condition), the extra rows
  solved in least squares. The interior problem then has only the trivial solution at
  every frequency, while the exterior potential is unchanged. Accurate at the default
  panels, but it suppresses sharp gap resonances of twin sections (docs/validation.md 6b).
- ``'lid_dipoles'``: the extended boundary integral equations of Lee, Newman & Zhu (1996)
  in 2D: a dipole density μ on lid panels joins Green's identity on the body, and the lid
  carries its own equation, the interior identity plus -2π μ. The system stays square: at
  every frequency it has one solution, μ = 0 in the continuous limit. It keeps the gap
  resonances (a resonant potential violates the least-squares lid rows' discretisation
  error by much more than the body rows' small residual) but is less accurate elsewhere
  at the default panels (docs/theory_hydro.md).

Both share the mesh, the influence matrices and the post-processing; only the lid
unknowns, the lid equations and the lid term of the far field differ.

``'auto'`` (the default) takes the best of both, frequency by frequency: it solves with
``'lid_rows'`` and checks the two conservation identities that every exact solution obeys
(radiation damping equals radiated energy, |R|² + |T|² = 1). Where the least-squares lid
rows have suppressed a sharp gap resonance these fail by 10-100 %, against < 1 % elsewhere
at the default panels (docs/validation.md 6b); those frequencies are solved again with
``'lid_dipoles'``, whose result is kept where it satisfies the identities better.

The twin section is symmetric about y = 0 (and a single demihull about its centre plane),
so the problem is solved as a symmetric and an antisymmetric half problem.
"""

import contextlib
import ctypes
import ctypes.util
import dataclasses
from dataclasses import dataclass
import functools
import glob
import os

import numpy as np
from scipy.linalg import lapack

from twinhull_ros.constants import GRAVITY_M_S2, RHO_FRESH_WATER_KG_M3
from twinhull_ros.hull import sections
from twinhull_ros.hydro import green
from twinhull_ros.hydro.coefficients import FREQUENCY_FIELDS, N_MODES, SectionCoefficients

FREQUENCY_CHUNK = 16
"""Frequencies assembled and solved together (bounds the memory of the batched arrays)."""

SOLVER_CACHE_SIZE = 4
"""Sections whose frequency-independent solver is kept (up to ~15 MB each for a twin)."""

_SOLVER_CACHE = {}
"""Insertion-ordered cache of ``SectionSolver`` by section geometry and options."""

N_DIRECTIONS = 2
"""Beam-wave directions: 0 towards +y, 1 towards -y."""

LID_ROWS = 'lid_rows'
"""Least-squares lid rows (Ohmatsu); ``'auto'`` starts from them."""

LID_DIPOLES = 'lid_dipoles'
"""Square extended system with lid dipole densities (Lee, Newman & Zhu)."""

AUTO = 'auto'
"""``'lid_rows'``, and ``'lid_dipoles'`` where the lid rows break conservation (default)."""

IRREGULAR_FREQUENCY_METHODS = (AUTO, LID_ROWS, LID_DIPOLES)
"""Names accepted by ``solve_section(irregular_frequency_method=...)``."""

MESH_METHODS = (LID_ROWS, LID_DIPOLES)
"""The methods that are one discretisation (``'auto'`` combines them)."""

DEFAULT_IRREGULAR_FREQUENCY_METHOD = AUTO
"""Accurate at the default panels and at sharp gap resonances (module docstring)."""

CONSERVATION_LIMIT = 0.05
"""
``'auto'``: largest ``conservation_errors`` of a ``'lid_rows'`` solution kept as it is.

Measured at 48 panels over K T 0.05-3 (docs/validation.md 6b): where the lid rows are
right the errors stay below 1 % on smooth sections (single TW demihull 0.5 %, TW1 and twin
semicircles 2P/T = 3 below 3 %, at K T -> 3 where the panels become coarse) and below 9 %
on a rectangle (its corners, both methods alike); at suppressed gap resonances (TW2, twin
semicircles 2P/T = 5) they reach 85-99 %. Frequencies above the limit are solved again with
``'lid_dipoles'``; a false alarm only costs that second solve.
"""

LID_ROW_WEIGHT = 1.0
"""``'lid_rows'``: weight of the interior free-surface rows against the body rows."""

LID_SELF_COEFFICIENT = -2.0 * np.pi
"""
``'lid_dipoles'``: free term of the lid equations, the 2D analogue of Lee, Newman & Zhu's -4π.

Derived, not fitted: on the lid the Rankine dipoles of ln r1 + ln r2 cancel (∂G/∂n = K G
there), so the free term is that of the interior identity at a smooth point of the lid,
π for ln r, doubled by the free-surface image, with the sign of the interior side:
-2π (3D: 2π for 1/r, doubled, -4π). Real, so the system stays conservative (energy
identity at gap resonances); it also measured best among ±π, ±2π, -3π, -4π, ±2πi.
"""

LID_NODE_STRIDE = 2
"""
``'lid_dipoles'``: every n-th node of ``DemihullContour.lid_nodes``.

Half as many lid unknowns, same results.
"""

LID_SLOPE_NEAR_PANELS = 2.0
"""
Body panels nearer to a lid point than this many panel lengths get the slope correction.

Wider radii help the TW twins (TW1 48/96 change 1.45 % -> 1.1 % at 8) but break the
rectangle's energy identity at 80 panels (0.45 % at 2, 0.72 % at 8, 0.88 % at 16; limit
0.5 %).
"""

LID_SLOPE_GAUSS_POINTS = 16
"""Gauss points per body panel for the first moments of the lid rows' slope correction."""

_MIRROR_TOLERANCE = 1e-6
"""Mirror panels must match to this fraction of the shortest panel length."""

HEAP_MMAP_THRESHOLD_BYTES = 32 * 2 ** 20
"""``retain_heap_memory``: arrays below this size come from the heap (glibc's maximum)."""

HEAP_TRIM_THRESHOLD_BYTES = 64 * 2 ** 20
"""``retain_heap_memory``: free heap kept before it is returned to the system."""

_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
"""glibc ``mallopt`` parameter numbers (malloc.h)."""

_DIRECTION_SIGN = np.array([1.0, -1.0])
"""+1 for the wave travelling towards +y (e^{-iKy}), -1 towards -y."""


@dataclass(frozen=True)
class SectionMesh:
    """
    Panels of a section: wetted contour(s) and interior free-surface lids.

    Attributes
    ----------
    starts, ends : (N, 2) float
        Wetted panel end points [m], per demihull starboard waterline -> keel -> port.
    hull : (N,) int
        Demihull index of every wetted panel.
    lid_points : (L, 2) float
        Points [m] on the interior free surface z = 0 of each demihull where the extended
        equations are written (L = 0 without irregular-frequency removal); for
        ``'lid_dipoles'`` the midpoints of the lid panels.
    hull_centres_y : (H,) float
        y [m] of each demihull's centre plane.
    lid_starts, lid_ends : (D, 2) float
        ``'lid_dipoles'`` only: end points [m] of the lid panels that carry the dipole
        unknowns (D = L; no lid panel straddles y = 0); D = 0 for ``'lid_rows'``, whose
        lid has equations but no unknowns.

    """

    starts: np.ndarray
    ends: np.ndarray
    hull: np.ndarray
    lid_points: np.ndarray
    hull_centres_y: np.ndarray
    lid_starts: np.ndarray
    lid_ends: np.ndarray

    @property
    def lid_dipoles(self):
        """Tell whether the lid carries dipole unknowns (method ``'lid_dipoles'``)."""
        return len(self.lid_starts) > 0

    @property
    def midpoints(self):
        """(N, 2) [m] collocation points of the wetted panels."""
        return 0.5 * (self.starts + self.ends)

    @property
    def lengths(self):
        """(N,) [m] wetted panel lengths."""
        return np.hypot(*(self.ends - self.starts).T)

    @property
    def normals(self):
        """(N, 2) unit normals into the fluid (contours run counter-clockwise)."""
        chord = self.ends - self.starts
        return np.column_stack([chord[:, 1], -chord[:, 0]]) / self.lengths[:, None]


def build_mesh(demihull, half_separation_m=None, panels_per_demihull=None,
               remove_irregular=True,
               irregular_frequency_method=LID_ROWS):
    """
    Panel a single demihull (centre plane y = 0) or a twin section (y = ∓P).

    The lid follows ``irregular_frequency_method`` (``IRREGULAR_FREQUENCY_METHODS``):
    collocation points only for ``'lid_rows'``, panels for ``'lid_dipoles'``.
    """
    method = _validate_mesh_method(irregular_frequency_method)
    if half_separation_m is None:
        hull_nodes = [demihull.panels(panels_per_demihull)]
        lid_nodes = [demihull.lid_nodes(panels_per_demihull)]
        centres = np.array([0.0])
    else:
        hull_nodes, lid_nodes = sections.twin_panels(demihull, half_separation_m,
                                                     panels_per_demihull)
        p = float(half_separation_m)
        centres = np.array([-p, p])
    starts = np.vstack([n[:-1] for n in hull_nodes])
    ends = np.vstack([n[1:] for n in hull_nodes])
    hull = np.concatenate([np.full(len(n) - 1, h) for h, n in enumerate(hull_nodes)])
    lid_starts = lid_ends = lid_points = np.zeros((0, 2))
    if remove_irregular and method == LID_DIPOLES:
        # A single demihull's lid is split at y = 0 so that its halves mirror each other.
        lid_nodes = [_split_at_centre_plane(_coarsen(n)) for n in lid_nodes]
        lid_starts = np.vstack([n[:-1] for n in lid_nodes])
        lid_ends = np.vstack([n[1:] for n in lid_nodes])
        lid_points = 0.5 * (lid_starts + lid_ends)
    elif remove_irregular:
        lid_points = np.vstack([demihull.lid_points(panels_per_demihull) + (centre, 0.0)
                                for centre in centres])
    return SectionMesh(starts, ends, hull, lid_points, centres, lid_starts, lid_ends)


def _coarsen(nodes):
    """Keep every ``LID_NODE_STRIDE``-th lid node counted from either end (symmetric)."""
    every = np.arange(0, len(nodes), LID_NODE_STRIDE)
    return nodes[np.union1d(every, len(nodes) - 1 - every)]


def _split_at_centre_plane(nodes):
    """Insert the point y = 0 into lid nodes (L + 1, 2) that span it without a node there."""
    y = nodes[:, 0]
    if y[0] < 0.0 < y[-1] and not np.any(y == 0.0):
        nodes = np.insert(nodes, np.searchsorted(y, 0.0), [0.0, 0.0], axis=0)
    return nodes


def solve_section(demihull, omega, *, half_separation_m=None, rho=RHO_FRESH_WATER_KG_M3,
                  gravity=GRAVITY_M_S2, reference_point=(0.0, 0.0), panels_per_demihull=None,
                  remove_irregular=True,
                  irregular_frequency_method=DEFAULT_IRREGULAR_FREQUENCY_METHOD):
    """
    Solve the radiation and diffraction problems of a section for many frequencies.

    Parameters
    ----------
    demihull : hull.sections.DemihullContour
        Section of one demihull about its own centre plane.
    omega : (F,) float
        Circular frequencies [rad/s], finite, > 0, strictly ascending.
    half_separation_m : float, optional
        P [m]: None for the single demihull (centre plane y = 0, model 'single'); otherwise
        the twin section with demihulls at y = -P (index 0) and y = +P (index 1), 'exact'.
    rho, gravity : float
        Density [kg/m³] and gravity [m/s²].
    reference_point : (2,) float
        (y_r, z_r) [m] of the roll axis and of the moments of the whole section.
    panels_per_demihull : int, optional
        Wetted panels per demihull (default ``hull.sections.DEFAULT_PANELS_PER_DEMIHULL``).
    remove_irregular : bool
        Add the interior free-surface lids that remove irregular frequencies (False: no
        removal at all, whatever the method).
    irregular_frequency_method : str
        How the lids remove them, one of ``IRREGULAR_FREQUENCY_METHODS``: ``'auto'``
        (default: ``'lid_rows'``, and ``'lid_dipoles'`` at the frequencies where the lid
        rows break conservation by more than ``CONSERVATION_LIMIT``), ``'lid_rows'``
        (least-squares lid rows, the most accurate at the default panels, but it
        suppresses sharp twin gap resonances) or ``'lid_dipoles'`` (square system with lid
        dipoles; converged gap resonances, less accurate elsewhere at 48 panels). See
        docs/theory_hydro.md. ValueError for any other name.

    Returns
    -------
    hydro.coefficients.SectionCoefficients
        Every field filled, conventions of docs/conventions.md.

    """
    omega = validate_frequencies(omega)
    rho = _positive('rho', rho)
    gravity = _positive('gravity', gravity)
    reference = np.asarray(reference_point, dtype=float)
    if reference.shape != (2,) or not np.all(np.isfinite(reference)):
        raise ValueError(f'reference_point must be two finite numbers, got {reference_point!r}')
    method = validate_irregular_frequency_method(irregular_frequency_method)
    model = 'single' if half_separation_m is None else 'exact'

    def solve_with(mesh_method, frequencies):
        solver = section_solver(demihull, half_separation_m, panels_per_demihull,
                                remove_irregular, mesh_method)
        return solver.solve(frequencies, rho=rho, gravity=gravity, reference_point=reference,
                            model=model)

    if method != AUTO or not remove_irregular:
        return solve_with(LID_ROWS if method == AUTO else method, omega)
    result = solve_with(LID_ROWS, omega)
    errors = conservation_errors(result)
    suspect = np.flatnonzero(errors > CONSERVATION_LIMIT)
    if suspect.size == 0:
        return result
    second = solve_with(LID_DIPOLES, omega[suspect])
    better = conservation_errors(second) < errors[suspect]
    return _replace_frequencies(result, suspect[better], second, np.flatnonzero(better))


def conservation_errors(coefficients):
    """
    Return (F,) the worst violation of the conservation identities at each frequency.

    The largest of |B_jj - B_rad,j| / max(B_jj, B_rad,j) over the radiation modes
    (B_rad,j = ρ g² (|a+|² + |a-|²) / (2 ω³), the damping from the radiated energy) and of
    | |R|² + |T|² - 1 | over the beam-wave directions. Each frequency on its own, so that a
    solve of one frequency gives the same answer as a solve of many.
    """
    far = coefficients.far_field_amplitude
    radiated = coefficients.rho * coefficients.gravity ** 2 * np.sum(np.abs(far) ** 2, axis=-1)
    radiated /= 2.0 * coefficients.omega[:, None] ** 3
    damping = np.diagonal(coefficients.damping, axis1=1, axis2=2)
    scale = np.maximum(np.maximum(np.abs(damping), radiated), np.finfo(float).tiny)
    radiation = np.max(np.abs(damping - radiated) / scale, axis=1)
    energy = np.abs(coefficients.reflection) ** 2 + np.abs(coefficients.transmission) ** 2
    diffraction = np.max(np.abs(energy - 1.0).reshape(len(coefficients.omega), -1), axis=1)
    return np.maximum(radiation, diffraction)


def _replace_frequencies(result, rows, other, other_rows):
    """Return ``result`` with the frequency rows ``rows`` taken from ``other``'s ``other_rows``."""
    if rows.size == 0:
        return result
    merged = {}
    for name in FREQUENCY_FIELDS:
        values = getattr(result, name).copy()
        values[rows] = getattr(other, name)[other_rows]
        merged[name] = values
    return dataclasses.replace(result, **merged)


def section_solver(demihull, half_separation_m=None, panels_per_demihull=None,
                   remove_irregular=True,
                   irregular_frequency_method=LID_ROWS):
    """
    Return the (cached) frequency-independent ``SectionSolver`` of a section.

    The geometry work (panels, exact Rankine integrals, series powers) is kept for the last
    ``SOLVER_CACHE_SIZE`` sections, so solving one section again for other frequencies, or
    many identical stations of a parallel middle body, costs only the frequency work.
    """
    method = _validate_mesh_method(irregular_frequency_method)
    points = np.ascontiguousarray(demihull.half_points, dtype=float)
    key = (points.tobytes(), points.shape,
           None if half_separation_m is None else float(half_separation_m),
           panels_per_demihull, bool(remove_irregular), method if remove_irregular else None)
    solver = _SOLVER_CACHE.pop(key, None)
    if solver is None:
        solver = SectionSolver(build_mesh(demihull, half_separation_m, panels_per_demihull,
                                          remove_irregular, method))
    _SOLVER_CACHE[key] = solver
    while len(_SOLVER_CACHE) > SOLVER_CACHE_SIZE:
        _SOLVER_CACHE.pop(next(iter(_SOLVER_CACHE)))
    return solver


def validate_irregular_frequency_method(name):
    """Return ``name`` if it is one of ``IRREGULAR_FREQUENCY_METHODS``, else ValueError."""
    if not isinstance(name, str) or name not in IRREGULAR_FREQUENCY_METHODS:
        choices = ', '.join(repr(m) for m in IRREGULAR_FREQUENCY_METHODS)
        raise ValueError(f'irregular_frequency_method must be one of {choices}, got {name!r}')
    return name


def _validate_mesh_method(name):
    """Return ``name`` if it is one of ``MESH_METHODS`` (``'auto'`` is not one mesh)."""
    validate_irregular_frequency_method(name)
    if name not in MESH_METHODS:
        raise ValueError(f'a section mesh needs one of {MESH_METHODS}, got {name!r}')
    return name


def validate_frequencies(omega):
    """Return ω as a 1-D float array or raise ValueError (non-finite, <= 0, not ascending)."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.ndim != 1 or omega.size == 0:
        raise ValueError(f'omega must be a non-empty 1-D array, got shape {omega.shape}')
    if not np.all(np.isfinite(omega)):
        raise ValueError('omega contains NaN or infinite values')
    if np.any(omega <= 0.0):
        raise ValueError('omega must be > 0 rad/s')
    if np.any(np.diff(omega) <= 0.0):
        raise ValueError('omega must be strictly ascending')
    return omega


class SectionSolver:
    """Frequency-independent part of a section problem, reusable for many frequencies."""

    def __init__(self, mesh):
        """
        Precompute the Rankine influence matrices of ``mesh`` on its port half.

        The irregular-frequency method is the mesh's: lid dipole unknowns if it has lid
        panels (``SectionMesh.lid_dipoles``), least-squares lid rows otherwise.
        """
        self.mesh = mesh
        self.n_body = len(mesh.starts)
        self.mirror = _mirror_panels(mesh)
        midpoints = mesh.midpoints
        # Collocation on the port half only (y > 0); its mirror images are implied.
        self.half = np.flatnonzero(midpoints[:, 0] > 0.0)
        if 2 * self.half.size != self.n_body:
            raise ValueError('a panel midpoint lies on the symmetry plane y = 0')
        lid_points = mesh.lid_points
        if mesh.lid_dipoles:
            self.lid_half = np.flatnonzero(lid_points[:, 0] > 0.0)
            if 2 * self.lid_half.size != len(lid_points):
                raise ValueError('a lid panel midpoint lies on the symmetry plane y = 0')
            self.lid_image = _mirror_points(lid_points)[self.lid_half]
            lid_rows = lid_points[self.lid_half]
        else:
            # Lid rows only: no lid unknowns; a point on y = 0 serves the even parity.
            self.lid_half = self.lid_image = np.zeros(0, dtype=int)
            lid_rows = lid_points[lid_points[:, 0] >= 0.0]
        fields = np.vstack([midpoints[self.half], lid_rows])
        # Influence columns ordered (port half, their mirror images): the symmetric and
        # antisymmetric matrices are then sums and differences of two contiguous blocks.
        # Lid dipole panels follow in the same order (only their single layer is used).
        order = np.concatenate([self.half, self.mirror[self.half]])
        lid_order = np.concatenate([self.lid_half, self.lid_image])
        upward = np.tile([0.0, 1.0], (lid_order.size, 1))
        self.influence = green.PanelInfluence(
            fields, np.vstack([mesh.starts[order], mesh.lid_starts[lid_order]]),
            np.vstack([mesh.ends[order], mesh.lid_ends[lid_order]]),
            np.vstack([mesh.normals[order], upward]))
        if mesh.lid_dipoles:
            # A lid point near a waterline sees the adjacent body panels at less than a panel
            # length, where a constant potential per panel errs at first order and would
            # feed a spurious lid density; the slope term makes that error second order.
            slope = _rankine_first_moments(lid_points[self.lid_half], mesh.starts, mesh.ends,
                                           mesh.normals) @ _contour_slopes(mesh)
            own, mirrored = slope[:, self.half], slope[:, self.mirror[self.half]]
            self.lid_slope_correction = np.stack([own + mirrored, own - mirrored])
            self.lid_gauss_points, self.lid_weights = green.gauss_points(mesh.lid_starts,
                                                                         mesh.lid_ends)
        self.body_points, self.body_weights = green.gauss_points(mesh.starts, mesh.ends)

    def solve(self, omega, *, rho, gravity, reference_point, model):
        """Solve for ω (F,) and return the ``SectionCoefficients``."""
        k = omega ** 2 / gravity
        with single_threaded_blas():
            # The incident wave at the Gauss points serves the boundary condition and the
            # forces; only the influence matrices need frequency chunks (memory).
            incident = incident_potential(self.body_points.reshape(-1, 2), k, omega, gravity)
            velocity = self._normal_velocities(k, (0.0, reference_point[1]), incident[1])
            potential = np.empty_like(velocity)
            lid_potential = np.empty((len(k), len(self.mesh.lid_starts)) + velocity.shape[2:],
                                     dtype=complex)
            for start in range(0, len(omega), FREQUENCY_CHUNK):
                chunk = slice(start, start + FREQUENCY_CHUNK)
                potential[chunk], lid_potential[chunk] = self._potentials(k[chunk],
                                                                          velocity[chunk])
            # Roll about (y_r, z_r) = roll about (0, z_r) - y_r heave.
            potential[..., 2] -= reference_point[0] * potential[..., 1]
            lid_potential[..., 2] -= reference_point[0] * lid_potential[..., 1]
            velocity[..., 2] -= reference_point[0] * velocity[..., 1]
            far = self._far_field(potential, lid_potential, velocity, k)
            fields = self._coefficients(omega, k, rho, gravity, reference_point,
                                        potential[..., :N_MODES], potential[..., N_MODES:],
                                        far, incident[0])
        mesh = self.mesh
        return SectionCoefficients(
            omega=omega, rho=rho, gravity=gravity, reference_point=reference_point,
            hull_centres_y=mesh.hull_centres_y, panel_midpoints=mesh.midpoints,
            panel_normals=mesh.normals, panel_lengths=mesh.lengths, panel_hull=mesh.hull,
            model=model, **fields)

    def _potentials(self, k, velocity):
        """
        Return the panel potentials (F, N, 5) and lid densities (F, D, 5) for K (F,).

        ``velocity`` (F, N, 5) are the normal velocities of ``_normal_velocities`` with the
        roll axis on the centre plane, (0, z_r). The lid densities are those of
        ``'lid_dipoles'`` (D = 0 for ``'lid_rows'``, whose lid rows make the system
        overdetermined and are solved in least squares).
        """
        single, double = self.influence.evaluate(k)
        half, image = self.half, self.mirror[self.half]
        n_half = half.size
        lid_single = single[..., 2 * n_half:]
        sway, heave, roll = velocity[..., 0], velocity[..., 1], velocity[..., 2]
        incident_even = 0.5 * (velocity[..., 3] + velocity[..., 4])
        incident_odd = 0.5 * (velocity[..., 3] - velocity[..., 4])
        # Both parities in one batch: [matrix | right-hand sides], the even one with a
        # zero third column (it has two right-hand sides, the odd one three).
        n_rhs = 3
        n_lid = self.lid_half.size
        n_unknowns = n_half + n_lid
        # Rows: body, then lid (as many as lid unknowns for 'lid_dipoles', more for rows).
        system = np.zeros((2, len(k), single.shape[1], n_unknowns + n_rhs), dtype=complex)
        own, mirrored = double[..., :n_half], double[..., n_half:2 * n_half]
        np.add(own, mirrored, out=system[0, ..., :n_half])
        np.subtract(own, mirrored, out=system[1, ..., :n_half])
        rows = np.arange(n_half)
        system[:, :, rows, rows] += np.pi
        if n_lid:
            # Lid dipoles: on z = 0 the source normal derivative of G is K G (G satisfies
            # the free-surface condition in the source point too), so only S is needed.
            lid_single = lid_single * k[:, None, None]
            lid_own, lid_mirrored = lid_single[..., :n_lid], lid_single[..., n_lid:]
            np.add(lid_own, lid_mirrored, out=system[0, ..., n_half:n_unknowns])
            np.subtract(lid_own, lid_mirrored, out=system[1, ..., n_half:n_unknowns])
            lid_rows = np.arange(n_half, n_unknowns)
            system[:, :, lid_rows, lid_rows] += LID_SELF_COEFFICIENT
            system[..., n_half:, :n_half] += self.lid_slope_correction[:, None]
        own, mirrored = single[..., :n_half], single[..., n_half:2 * n_half]
        even_data = np.stack([heave, incident_even], axis=-1)[:, half]
        odd_data = np.stack([sway, roll, incident_odd], axis=-1)[:, half]
        np.matmul(own + mirrored, even_data,
                  out=system[0, ..., n_unknowns:n_unknowns + 2])
        np.matmul(own - mirrored, odd_data, out=system[1, ..., n_unknowns:])
        if LID_ROW_WEIGHT != 1.0 and not n_lid:
            system[:, :, n_half:] *= LID_ROW_WEIGHT
        flat = system.reshape((-1,) + system.shape[2:])
        solution = _solve_augmented(flat, n_unknowns).reshape((2, len(k), n_unknowns, n_rhs))
        lid = _unfold_parities(solution[:, :, n_half:], self.lid_half, self.lid_image,
                               len(self.mesh.lid_starts))
        solution = solution[:, :, :n_half]
        potential = np.empty_like(velocity)
        potential[:, half, 1], potential[:, half, 3] = solution[0, ..., 0], solution[0, ..., 1]
        potential[:, image, 1] = solution[0, ..., 0]
        even = solution[0, ..., 1]
        potential[:, half, 0], potential[:, half, 2] = solution[1, ..., 0], solution[1, ..., 1]
        potential[:, image, 0] = -solution[1, ..., 0]
        potential[:, image, 2] = -solution[1, ..., 1]
        odd = solution[1, ..., 2]
        # Incident waves from either side are the sum and difference of the two parities.
        potential[:, half, 3], potential[:, image, 3] = even + odd, even - odd
        potential[:, half, 4], potential[:, image, 4] = even - odd, even + odd
        return potential, lid

    def _normal_velocities(self, k, reference_point, gradient):
        """(F, N, 5) panel-mean ∂φ/∂n: unit radiation modes, then minus the incident waves."""
        mesh = self.mesh
        modes = generalised_normals(mesh.midpoints, mesh.normals, reference_point)
        gradient = gradient.reshape((len(k),) + self.body_points.shape[:2] + (N_DIRECTIONS, 2))
        mean_gradient = np.einsum('fngdc,ng->fndc', gradient, self.body_weights)
        mean_gradient /= mesh.lengths[None, :, None, None]
        incident_normal = np.einsum('fndc,nc->fnd', mean_gradient, mesh.normals)
        velocity = np.empty((len(k), len(modes), N_MODES + N_DIRECTIONS), dtype=complex)
        velocity[..., :N_MODES] = modes[None]
        velocity[..., N_MODES:] = -incident_normal
        return velocity

    def _far_field(self, potential, lid_potential, normal_velocity, k):
        """
        Far-field potential coefficients (F, 5, 2): y → +∞ (index 0) and y → -∞ (1).

        From Green's identity with G ~ 2πi e^{K(z+ζ)} e^{∓iK(y-η)}: the potential tends to
        c^± e^{Kz} e^{∓iKy} with c^± = -i ∫ (φ ∂/∂n - ∂φ/∂n) e^{Kζ ± iKη} ds, plus the lid
        dipoles of the extended representation, -i ∫_lid μ K e^{± iKη} ds, for
        ``'lid_dipoles'`` (the same representation gives the body potential, so far field
        and pressure agree; ``'lid_rows'`` has no lid term).
        """
        mesh = self.mesh
        eta = self.body_points[..., 0]
        zeta = self.body_points[..., 1]
        kk = k[:, None, None]
        sides = []
        for side in (1.0, -1.0):
            wave = np.exp(kk * (zeta + 1j * side * eta))
            moments = np.einsum('fng,ng->fn', wave, self.body_weights)
            # ∂/∂n of e^{Kζ ± iKη} = K (n_ζ ± i n_η) e^{...}.
            normal_factor = kk[..., 0] * (mesh.normals[None, :, 1]
                                          + 1j * side * mesh.normals[None, :, 0])
            integrand = (potential * normal_factor[..., None] - normal_velocity)
            coefficient = np.einsum('fn,fnk->fk', moments, integrand)
            if self.mesh.lid_dipoles:
                lid_wave = np.exp(1j * side * kk * self.lid_gauss_points[..., 0])
                lid_moments = kk[..., 0] * np.einsum('fng,ng->fn', lid_wave, self.lid_weights)
                coefficient = coefficient + np.einsum('fn,fnk->fk', lid_moments, lid_potential)
            sides.append(-1j * coefficient)
        return np.stack(sides, axis=-1)

    def _coefficients(self, omega, k, rho, gravity, reference_point, radiation, scattered, far,
                      phi0):
        """Integrate forces, added mass, damping, far field, Haskind and R/T."""
        mesh = self.mesh
        normals = mesh.normals
        lengths = mesh.lengths
        modes = generalised_normals(mesh.midpoints, normals, reference_point)
        weighted = modes * lengths[:, None]
        # ∫ψ_j n_i ds: force i per unit normal velocity potential of mode j.
        projection = np.einsum('ni,fnj->fij', weighted, radiation)
        added_mass = -rho * projection.real
        damping = rho * omega[:, None, None] * projection.imag
        far_radiation = far[:, :N_MODES]
        far_scattered = far[:, N_MODES:]
        far_field_amplitude = k[:, None, None] * far_radiation
        phi0 = phi0.reshape((len(k),) + self.body_points.shape[:2] + (N_DIRECTIONS,))
        phi0_integral = np.einsum('fngd,ng->fnd', phi0, self.body_weights)
        froude_krylov = 1j * omega[:, None, None] * rho * np.einsum(
            'ni,fnd->fid', modes, phi0_integral)
        diffraction = 1j * omega[:, None, None] * rho * np.einsum(
            'ni,fnd->fid', weighted, scattered)
        exciting = froude_krylov + diffraction
        # Haskind: X_i(towards +y) = iρg ψ_i^-, X_i(towards -y) = iρg ψ_i^+.
        haskind = 1j * rho * gravity * far_radiation[..., ::-1]
        scattered_elevation = -1j * omega[:, None, None] / gravity * far_scattered
        # scattered_elevation[f, d, s]: direction d, side s (0: y → +∞, 1: y → -∞).
        transmission = 1.0 + np.stack([scattered_elevation[:, 0, 0],
                                       scattered_elevation[:, 1, 1]], axis=-1)
        reflection = np.stack([scattered_elevation[:, 0, 1], scattered_elevation[:, 1, 0]],
                              axis=-1)
        hull_am, hull_b, hull_x = self._hull_forces(omega, rho, reference_point, radiation,
                                                    scattered, phi0_integral)
        return {
            'added_mass': added_mass, 'damping': damping,
            'far_field_amplitude': far_field_amplitude, 'exciting_force': exciting,
            'exciting_force_haskind': haskind, 'froude_krylov_force': froude_krylov,
            'reflection': reflection, 'transmission': transmission,
            'hull_added_mass': hull_am, 'hull_damping': hull_b, 'hull_exciting_force': hull_x,
            'radiation_potential': radiation, 'diffraction_potential': scattered,
        }

    def _hull_forces(self, omega, rho, reference_point, radiation, scattered, phi0_integral):
        """Radiation and exciting forces on each demihull alone about (y_h, z_r)."""
        mesh = self.mesh
        n_hulls = len(mesh.hull_centres_y)
        f_count = len(omega)
        hull_am = np.zeros((f_count, n_hulls, N_MODES, N_MODES))
        hull_b = np.zeros_like(hull_am)
        hull_x = np.zeros((f_count, n_hulls, N_MODES, N_DIRECTIONS), dtype=complex)
        for h, centre in enumerate(mesh.hull_centres_y):
            on_hull = mesh.hull == h
            own = generalised_normals(mesh.midpoints[on_hull], mesh.normals[on_hull],
                                      (centre, reference_point[1]))
            weighted = own * mesh.lengths[on_hull, None]
            projection = np.einsum('ni,fnj->fij', weighted, radiation[:, on_hull])
            hull_am[:, h] = -rho * projection.real
            hull_b[:, h] = rho * omega[:, None, None] * projection.imag
            pressure_potential = phi0_integral[:, on_hull] + (
                scattered[:, on_hull] * mesh.lengths[None, on_hull, None])
            hull_x[:, h] = 1j * omega[:, None, None] * rho * np.einsum(
                'ni,fnd->fid', own, pressure_potential)
        return hull_am, hull_b, hull_x


def _contour_slopes(mesh):
    """
    Return the (N, N) matrix of d/ds along each demihull contour from panel-midpoint values.

    Central differences in arc length; one-sided on the two waterline panels.
    """
    slopes = np.zeros((len(mesh.starts),) * 2)
    lengths = mesh.lengths
    for hull in np.unique(mesh.hull):
        panels = np.flatnonzero(mesh.hull == hull)
        arc = np.cumsum(lengths[panels]) - 0.5 * lengths[panels]
        normals = mesh.normals[panels]
        # No difference across a corner of the contour, where the potential is not smooth.
        smooth = np.sum(normals[1:] * normals[:-1], axis=1) > np.cos(sections.CORNER_ANGLE_RAD)
        last = len(panels) - 1
        for position, panel in enumerate(panels):
            before = position - 1 if position > 0 and smooth[position - 1] else position
            after = position + 1 if position < last and smooth[position] else position
            if before == after:
                continue
            step = arc[after] - arc[before]
            slopes[panel, panels[after]] += 1.0 / step
            slopes[panel, panels[before]] -= 1.0 / step
    return slopes


def _rankine_first_moments(points, starts, ends, normals):
    """
    Return (M, N) ∫ (s - s_mid) ∂(ln r1 + ln r2)/∂n_q ds over each panel, for points on z <= 0.

    s is the arc length along the panel; Gauss–Legendre with ``LID_SLOPE_GAUSS_POINTS``.
    """
    abscissae, weights = np.polynomial.legendre.leggauss(LID_SLOPE_GAUSS_POINTS)
    fraction = 0.5 * (abscissae + 1.0)
    chord = ends - starts
    lengths = np.hypot(*chord.T)
    source = starts[:, None, :] + fraction[None, :, None] * chord[:, None, :]
    offset = (fraction - 0.5)[None, :] * lengths[:, None]
    dy = source[None, ..., 0] - points[:, None, None, 0]
    dz_direct = source[None, ..., 1] - points[:, None, None, 1]
    dz_image = source[None, ..., 1] + points[:, None, None, 1]
    n_y, n_z = normals[None, :, None, 0], normals[None, :, None, 1]
    kernel = ((n_y * dy + n_z * dz_direct) / (dy ** 2 + dz_direct ** 2)
              + (n_y * dy + n_z * dz_image) / (dy ** 2 + dz_image ** 2))
    moments = np.einsum('mng,ng,g->mn', kernel, offset * 0.5 * lengths[:, None], weights)
    midpoints = 0.5 * (starts + ends)
    distance = np.hypot(*(points[:, None, :] - midpoints[None]).transpose(2, 0, 1))
    return np.where(distance < LID_SLOPE_NEAR_PANELS * lengths[None], moments, 0.0)


def _unfold_parities(solution, half, image, count):
    """
    Lid densities (F, L, 5) of all modes from the (2, F, L/2, 3) half-problem solution.

    Same layout as the body potentials: even [heave, incident], odd [sway, roll, incident].
    """
    even, odd = solution[0], solution[1]
    lid = np.empty((even.shape[0], count, N_MODES + N_DIRECTIONS), dtype=complex)
    lid[:, half, 1], lid[:, image, 1] = even[..., 0], even[..., 0]
    lid[:, half, 0], lid[:, image, 0] = odd[..., 0], -odd[..., 0]
    lid[:, half, 2], lid[:, image, 2] = odd[..., 1], -odd[..., 1]
    lid[:, half, 3], lid[:, image, 3] = even[..., 1] + odd[..., 2], even[..., 1] - odd[..., 2]
    lid[:, half, 4], lid[:, image, 4] = even[..., 1] - odd[..., 2], even[..., 1] + odd[..., 2]
    return lid


def _mirror_panels(mesh):
    """Return the index of every panel's mirror image about y = 0 (ValueError if none)."""
    return _mirror_points(mesh.midpoints, mesh.lengths.min())


def _mirror_points(points, scale=None):
    """Return the index of every point's mirror image about y = 0 (ValueError if none)."""
    if len(points) == 0:
        return np.zeros(0, dtype=int)
    mirrored = points * np.array([-1.0, 1.0])
    distance = np.hypot(*(mirrored[:, None, :] - points[None, :, :]).transpose(2, 0, 1))
    mirror = np.argmin(distance, axis=1)
    if scale is None:
        gaps = np.hypot(*(points[:, None, :] - points[None, :, :]).transpose(2, 0, 1))
        scale = np.min(gaps + np.diag(np.full(len(points), np.inf)), initial=1.0)
    if np.any(distance[np.arange(len(mirror)), mirror] > _MIRROR_TOLERANCE * scale):
        raise ValueError('the section panels are not symmetric about y = 0')
    return mirror


def _least_squares(matrix, rhs):
    """
    Solve the (F, M, N) batch of systems, square or overdetermined (least squares).

    The extended rows on the interior free surface make the system overdetermined; its
    normal equations are well conditioned because the body rows are a second-kind operator.
    """
    if matrix.shape[1] == matrix.shape[2]:
        return np.linalg.solve(matrix, rhs)
    adjoint = np.conj(np.swapaxes(matrix, 1, 2))
    return np.linalg.solve(adjoint @ matrix, adjoint @ rhs)


def _solve_augmented(system, n_unknowns):
    """
    ``_least_squares`` of the (F, M, n + R) batch [matrix | right-hand sides] in one array.

    One product with the adjoint forms both sides of the normal equations.
    """
    matrix = system[..., :n_unknowns]
    if system.shape[1] == n_unknowns:
        return np.linalg.solve(matrix, system[..., n_unknowns:])
    both = np.conj(np.swapaxes(matrix, 1, 2)) @ system
    return _hermitian_solve(both[..., :n_unknowns], both[..., n_unknowns:])


def _hermitian_solve(normal, rhs):
    """
    Solve the (F, n, n) Hermitian positive definite batch by Cholesky (LAPACK zposv).

    Faster here than the batched LU of ``np.linalg.solve``, which takes over for a matrix
    that is not numerically positive definite.
    """
    solution = np.empty(rhs.shape, dtype=complex)
    for index in range(normal.shape[0]):
        _, value, info = lapack.zposv(normal[index], rhs[index])
        solution[index] = value if info == 0 else np.linalg.solve(normal[index], rhs[index])
    return solution


@contextlib.contextmanager
def single_threaded_blas():
    """
    Run the block with one OpenBLAS thread in the calling thread (no-op without OpenBLAS).

    The section matrices are small: on a shared 2-core machine BLAS threads only contend
    (measured here: the normal equations 40 times slower under load with two threads).
    ``openblas_set_num_threads_local`` changes the calling thread only and is restored.
    """
    setter = _openblas_thread_setter()
    if setter is None:
        yield
        return
    previous = setter(1)
    try:
        yield
    finally:
        setter(previous)


def retain_heap_memory(mmap_threshold_bytes=HEAP_MMAP_THRESHOLD_BYTES,
                       trim_threshold_bytes=HEAP_TRIM_THRESHOLD_BYTES):
    """
    Keep freed heap memory in the process (glibc ``mallopt``); opt-in, process-wide.

    A solve allocates and frees arrays of about 1-3 MB per frequency chunk; with glibc's
    default (dynamic) thresholds the heap is trimmed between chunks and the pages are
    faulted in again (measured here: about 7000 minor page faults and 8-14 ms of system time
    per 60-frequency twin solve of 45 ms). Batch programs (database builds, benchmarks) may
    call this once at start; a library never does it for them. Returns True if applied
    (False without glibc).
    """
    try:
        mallopt = ctypes.CDLL(ctypes.util.find_library('c') or 'libc.so.6').mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    return bool(mallopt(_M_MMAP_THRESHOLD, int(mmap_threshold_bytes))) and bool(
        mallopt(_M_TRIM_THRESHOLD, int(trim_threshold_bytes)))


@functools.lru_cache(maxsize=1)
def _openblas_thread_setter():
    """Return numpy's ``openblas_set_num_threads_local`` (ctypes) or None."""
    library_dir = os.path.join(os.path.dirname(os.path.dirname(np.__file__)), 'numpy.libs')
    for path in sorted(glob.glob(os.path.join(library_dir, '*openblas*'))):
        try:
            function = ctypes.CDLL(path).openblas_set_num_threads_local
        except (OSError, AttributeError):
            continue
        function.argtypes = [ctypes.c_int]
        function.restype = ctypes.c_int
        return function
    return None


def generalised_normals(points_yz, normals, reference_point):
    """Return the (N, 3) generalised normals (n_y, n_z, (y - y_r) n_z - (z - z_r) n_y)."""
    y = points_yz[:, 0] - reference_point[0]
    z = points_yz[:, 1] - reference_point[1]
    roll = y * normals[:, 1] - z * normals[:, 0]
    return np.column_stack([normals[:, 0], normals[:, 1], roll])


def incident_potential(points_yz, wave_number, omega, gravity):
    """
    Beam-sea incident potential per unit wave amplitude and its gradient.

    φ0 = (i g / ω) e^{Kz} e^{-i s K y}, s = +1 towards +y (direction 0), -1 towards -y, so
    the elevation -(iω/g) φ0 at z = 0 is e^{-i s K y}: crest at the origin at t = 0.

    Returns
    -------
    potential : (F, N, 2) complex
        φ0 [m²/s per m].
    gradient : (F, N, 2, 2) complex
        (∂φ0/∂y, ∂φ0/∂z) per direction [m/s per m].

    """
    k = np.asarray(wave_number, float)[:, None, None]
    y = points_yz[None, :, None, 0]
    z = points_yz[None, :, None, 1]
    s = _DIRECTION_SIGN[None, None, :]
    potential = (1j * gravity / np.asarray(omega, float)[:, None, None]) * np.exp(
        k * z - 1j * s * k * y)
    gradient = np.stack([-1j * s * k * potential, k * potential], axis=-1)
    return potential, gradient


def _positive(label, value):
    """Return ``value`` as a float if finite and > 0, else raise ValueError."""
    value = float(value)
    if not np.isfinite(value) or value <= 0.0:
        raise ValueError(f'{label} must be finite and > 0, got {value}')
    return value
