# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""
The result of a 2D section problem: the contract between hydro and strip layers.

Every interaction model (``exact``, ``ohkusu``, ``none``) returns this same object, so the
strip theory never needs to know which model produced it. Conventions are those of
``docs/conventions.md``: time factor e^{+iωt}, modes 0 sway, 1 heave, 2 roll about the
reference point, demihull 0 starboard (y < 0), demihull 1 port (y > 0), beam-wave
direction 0 towards +y (β = 90°), 1 towards −y (β = 270°).

Shapes use ``F`` frequencies, ``N`` panels, ``H`` demihulls (1 or 2).
"""

from dataclasses import dataclass

import numpy as np

SWAY, HEAVE, ROLL = 0, 1, 2
"""Indices of the 2D modes in every mode axis."""

N_MODES = 3
"""Number of 2D modes (sway, heave, roll)."""

TOWARDS_PORT, TOWARDS_STARBOARD = 0, 1
"""Indices of the beam-wave direction axis: travelling towards +y (β = 90°), towards −y."""

STARBOARD_HULL, PORT_HULL = 0, 1
"""Indices of the demihull axis of a twin section."""


FREQUENCY_FIELDS = (
    'added_mass', 'damping', 'far_field_amplitude', 'exciting_force', 'exciting_force_haskind',
    'froude_krylov_force', 'reflection', 'transmission', 'hull_added_mass', 'hull_damping',
    'hull_exciting_force', 'radiation_potential', 'diffraction_potential')
"""``SectionCoefficients`` fields whose first axis is the frequency (besides ``omega``)."""


@dataclass(frozen=True)
class SectionCoefficients:
    """
    Hydrodynamic coefficients of one 2D section (one or two demihulls), per unit length.

    Attributes
    ----------
    omega : (F,) float
        Circular frequencies of oscillation [rad/s], ascending, > 0.
    rho, gravity : float
        Fluid density [kg/m³] and gravity [m/s²] the coefficients were made with.
    reference_point : (2,) float
        (y_r, z_r) [m] of the roll axis and of all moments.
    added_mass : (F, 3, 3) float
        A_ij [kg/m, kg, kg·m/m] (i force/moment component, j mode).
    damping : (F, 3, 3) float
        B_ij [kg/(m·s), kg/s, kg·m/(m·s)].
    far_field_amplitude : (F, 3, 2) complex
        a_j^± radiated wave amplitude per unit motion amplitude [m/m, m/rad]; last axis
        0 → y = +∞, 1 → y = −∞. |a_j^±| = Ā_j of the paper (phases: docs/conventions.md).
    exciting_force : (F, 3, 2) complex
        Wave exciting force/moment per unit incident amplitude (Froude–Krylov +
        diffraction) by pressure integration [N/m/m, N·m/m/m]; last axis beam direction.
    exciting_force_haskind : (F, 3, 2) complex
        The same by the Haskind relation from the radiation far field (checks the former).
    froude_krylov_force : (F, 3, 2) complex
        Froude–Krylov part of ``exciting_force``.
    reflection, transmission : (F, 2) complex
        Reflection and transmission coefficients of the fixed section per beam direction.
    hull_added_mass, hull_damping : (F, H, 3, 3) float
        Radiation force on demihull h alone: component i (F_y, F_z, M_x about that
        demihull's own centre (y_h, z_r)) due to mode j of the whole section.
    hull_exciting_force : (F, H, 3, 2) complex
        Beam-wave exciting force on demihull h alone, components as above.
    hull_centres_y : (H,) float
        y_h [m] of each demihull's centre plane (0 for a single hull; −P, +P for a twin).
    panel_midpoints : (N, 2) float
        (y, z) [m] of the panel collocation points on the wetted contour(s).
    panel_normals : (N, 2) float
        Unit normal (n_y, n_z) pointing into the fluid.
    panel_lengths : (N,) float
        Panel lengths [m].
    panel_hull : (N,) int
        Demihull index of every panel.
    radiation_potential : (F, N, 3) complex
        ψ_j at the panels for unit normal VELOCITY amplitude of mode j (∂ψ_j/∂n = n_j)
        [m²/s per m/s]; STF strip theory integrates it against oblique incident waves.
    diffraction_potential : (F, N, 2) complex
        Scattered potential of the fixed section per unit incident amplitude [m²/s/m].
    model : str
        Interaction model that produced it: 'exact', 'ohkusu', 'none' or 'single'.

    """

    omega: np.ndarray
    rho: float
    gravity: float
    reference_point: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    far_field_amplitude: np.ndarray
    exciting_force: np.ndarray
    exciting_force_haskind: np.ndarray
    froude_krylov_force: np.ndarray
    reflection: np.ndarray
    transmission: np.ndarray
    hull_added_mass: np.ndarray
    hull_damping: np.ndarray
    hull_exciting_force: np.ndarray
    hull_centres_y: np.ndarray
    panel_midpoints: np.ndarray
    panel_normals: np.ndarray
    panel_lengths: np.ndarray
    panel_hull: np.ndarray
    radiation_potential: np.ndarray
    diffraction_potential: np.ndarray
    model: str

    @property
    def wave_number(self):
        """Deep-water wave number K = ω²/g [1/m], shape (F,)."""
        return self.omega ** 2 / self.gravity
