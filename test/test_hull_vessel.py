# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""Tests of the vessel files and the hydrostatics against Table 1 of Ohkusu & Takaki."""

import os

import numpy as np
import pytest

from twinhull_ros.hull.hydrostatics import vessel_hydrostatics
from twinhull_ros.hull.vessel import load_vessel
from twinhull_ros.hull.vessel import vessel_from_dict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VESSELS = os.path.join(ROOT, 'config', 'vessels')
OFFSETS = os.path.join(VESSELS, 'ohkusu_demihull_offsets.csv')
DRAFT = 0.18
TABLE_1 = {
    'tw1': {'volume': 0.414, 'gm_over_t': 1.950, 'spacing': 3.0},
    'tw2': {'volume': 0.414, 'gm_over_t': 6.272, 'spacing': 5.0},
}
"""Ohkusu & Takaki's Table 1 (ohkusu_models.md)."""


def _vessel(name):
    return load_vessel(os.path.join(VESSELS, f'{name}.yaml'))


@pytest.mark.parametrize('name', sorted(TABLE_1))
def test_twin_hulls_reproduce_table_1_within_one_percent(name):
    vessel = _vessel(name)
    statics = vessel_hydrostatics(vessel)
    kg = vessel.centre_of_gravity[2] + vessel.draft_m
    gm_t, _ = statics.metacentric_heights(kg)
    expected = TABLE_1[name]
    assert statics.displaced_volume_m3 == pytest.approx(expected['volume'], rel=0.01)
    assert gm_t / DRAFT == pytest.approx(expected['gm_over_t'], rel=0.01)
    assert 2.0 * vessel.half_separation_m / DRAFT == pytest.approx(expected['spacing'])
    assert kg / DRAFT == pytest.approx(1.336)
    assert vessel.radii_of_gyration_m[1] / vessel.length_m == pytest.approx(0.262)


def test_single_hull_volume_and_form_coefficients():
    vessel = _vessel('single_hull')
    statics = vessel_hydrostatics(vessel)
    assert statics.displaced_volume_m3 == pytest.approx(0.207, rel=0.01)
    # Analytic form: C_W = 1 - 0.4 * (1/3) and KB/T from the superellipse closed form.
    assert statics.waterplane_area_m2 / (4.0 * 0.36) == pytest.approx(1.0 - 0.4 / 3.0)
    assert statics.kb_m / DRAFT == pytest.approx(0.5285, abs=1e-4)
    assert vessel.mass_kg == pytest.approx(1000.0 * statics.displaced_volume_m3)


def test_transverse_inertia_is_parallel_axis_sum():
    single = vessel_hydrostatics(_vessel('single_hull'))
    twin = vessel_hydrostatics(_vessel('tw1'))
    p = 0.27
    expected = 2.0 * (single.transverse_waterplane_inertia_m4 + single.waterplane_area_m2 * p ** 2)
    assert twin.transverse_waterplane_inertia_m4 == pytest.approx(expected, rel=1e-12)
    assert twin.longitudinal_waterplane_inertia_m4 == pytest.approx(
        2.0 * single.longitudinal_waterplane_inertia_m4, rel=1e-12)


def test_full_scale_vessel_is_froude_scaled_tw1():
    model = vessel_hydrostatics(_vessel('tw1'))
    full_vessel = _vessel('research_catamaran_40m')
    full = vessel_hydrostatics(full_vessel)
    assert full.displaced_volume_m3 == pytest.approx(1000.0 * model.displaced_volume_m3)
    assert full_vessel.mass_kg == pytest.approx(1025.0 * full.displaced_volume_m3)
    assert full.bm_transverse_m == pytest.approx(10.0 * model.bm_transverse_m)
    assert full_vessel.length_m == 40.0 and full_vessel.rho == 1025.0


def test_offsets_file_gives_the_analytic_hydrostatics(tmp_path):
    document = _document(hull={'form': 'offsets', 'offsets_file': OFFSETS})
    offsets = vessel_hydrostatics(vessel_from_dict(document))
    analytic = vessel_hydrostatics(_vessel('tw1'))
    # Trapezoid rules over 41 stations and 15 waterlines: agreement within 1 %.
    assert offsets.displaced_volume_m3 == pytest.approx(analytic.displaced_volume_m3, rel=0.01)
    assert offsets.transverse_waterplane_inertia_m4 == pytest.approx(
        analytic.transverse_waterplane_inertia_m4, rel=0.01)
    assert offsets.kb_m == pytest.approx(analytic.kb_m, rel=0.01)


def _document(**changes):
    document = {
        'name': 'test', 'length_m': 4.0,
        'hull': {'form': 'superellipse', 'demihull_half_breadth_m': 0.18, 'draft_m': 0.18,
                 'stations': 21},
        'demihulls': 2, 'spacing_ratio': 3.0,
        'mass': {'mass_kg': 'displacement', 'kg_m': 0.24048,
                 'roll_radius_of_gyration_m': 0.31896, 'pitch_radius_of_gyration_m': 1.048},
    }
    document.update(changes)
    return document


@pytest.mark.parametrize('changes, message', [
    ({'length_m': -1.0}, 'length_m must be > 0'),
    ({'demihulls': 3}, 'demihulls must be 1 or 2'),
    ({'spacing_ratio': 1.0}, 'would overlap'),
    ({'colour': 'red'}, 'unknown key'),
    ({'hull': {'form': 'box'}}, 'hull.form must be'),
    ({'mass': {'mass_kg': 100.0, 'kg_m': 0.24, 'roll_radius_of_gyration_m': 0.3,
               'pitch_radius_of_gyration_m': 1.0}}, 'would not float'),
    ({'mass': {'mass_kg': 'displacement', 'kg_m': 0.24, 'roll_radius_of_gyration_m': 0.2,
               'pitch_radius_of_gyration_m': 1.0}}, 'own roll inertia'),
    ({'mass': {'mass_kg': 'displacement', 'kg_m': 0.24}}, "missing key 'roll_radius"),
    ({'hydrodynamics': {'panels_per_demihull': 3}}, 'panels_per_demihull must be an integer'),
    ({'hydrodynamics': {'panels_per_demihull': 48.5}}, 'panels_per_demihull must be an'),
    ({'hydrodynamics': {'panels_per_demihull': True}}, 'panels_per_demihull must be an'),
    ({'hydrodynamics': {'irregular_frequency_method': 3}}, 'must be a name'),
    ({'hydrodynamics': {'panels': 48}}, 'unknown key'),
    ({'hydrodynamics': 'auto'}, 'hydrodynamics must be a mapping'),
])
def test_invalid_vessel_gives_clear_error(changes, message):
    with pytest.raises(ValueError, match=message):
        vessel_from_dict(_document(**changes))


def test_hydrodynamics_section_is_optional_and_kept():
    """Without the section both options are None (the solvers' defaults); given, kept."""
    default = vessel_from_dict(_document())
    assert (default.panels_per_demihull, default.irregular_frequency_method) == (None, None)
    chosen = vessel_from_dict(_document(hydrodynamics={
        'panels_per_demihull': 64, 'irregular_frequency_method': 'auto'}))
    assert (chosen.panels_per_demihull, chosen.irregular_frequency_method) == (64, 'auto')
    assert chosen.describe()['irregular_frequency_method'] == 'auto'


def test_load_vessel_reports_the_file(tmp_path):
    bad = tmp_path / 'bad.yaml'
    bad.write_text('name: [unclosed\n')
    with pytest.raises(ValueError, match='bad.yaml'):
        load_vessel(bad)
    with pytest.raises(ValueError, match='cannot read'):
        load_vessel(tmp_path / 'missing.yaml')


def test_stations_cover_the_length():
    vessel = _vessel('tw1')
    assert vessel.number_of_stations == 41
    assert np.allclose(vessel.stations_m[[0, -1]], [-2.0, 2.0])
    assert vessel.with_stations(11).number_of_stations == 11


def test_restoring_matrix_matches_metacentric_heights():
    from twinhull_ros.hull.hydrostatics import restoring_matrix
    vessel = _vessel('tw1')
    statics = vessel_hydrostatics(vessel)
    gm_t, gm_l = statics.metacentric_heights(vessel.centre_of_gravity[2] + vessel.draft_m)
    restoring = restoring_matrix(vessel)
    rho_g = vessel.rho * vessel.gravity
    assert restoring[1, 1] == pytest.approx(rho_g * statics.waterplane_area_m2)
    assert restoring[2, 2] == pytest.approx(rho_g * statics.displaced_volume_m3 * gm_t)
    assert restoring[3, 3] == pytest.approx(rho_g * statics.displaced_volume_m3 * gm_l)
    assert restoring[1, 3] == pytest.approx(0.0, abs=1e-9 * restoring[1, 1])


def test_shipped_offsets_example_vessel_matches_tw1():
    """config/vessels/tw1_from_offsets.yaml: a user's offsets table and masses, as TW1."""
    offsets_vessel = _vessel('tw1_from_offsets')
    offsets = vessel_hydrostatics(offsets_vessel)
    analytic_vessel = _vessel('tw1')
    analytic = vessel_hydrostatics(analytic_vessel)
    assert offsets.displaced_volume_m3 == pytest.approx(analytic.displaced_volume_m3, rel=0.01)
    kg_m = analytic_vessel.centre_of_gravity[2] + analytic.draft_m
    assert offsets.metacentric_heights(kg_m)[0] == pytest.approx(
        analytic.metacentric_heights(kg_m)[0], rel=0.01)
    assert offsets_vessel.mass_kg == pytest.approx(analytic_vessel.mass_kg, rel=0.01)
