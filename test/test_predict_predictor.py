# Copyright 2026 The twinhull_ros developers
# SPDX-License-Identifier: Apache-2.0
"""The predictor on synthetic RAO databases with analytic answers."""

import math
from pathlib import Path

import numpy as np
import pytest

from twinhull_ros.constants import GRAVITY_M_S2
from twinhull_ros.predict import predictor as predictor_module
from twinhull_ros.predict.predictor import (
    load_profile, MonitoringPoint, Predictor, PredictorProfile)
from twinhull_ros.rao.database import LOAD_NAMES, MOTION_NAMES, RaoDatabase
from twinhull_ros.seastate import spectra, statistics
from twinhull_ros.seastate.spectra import SeaState

PROJECT_ROOT = Path(__file__).resolve().parents[1]
SHIPPED_PROFILES = ('tw1.yaml', 'research_catamaran_40m.yaml')

SEA = SeaState(significant_wave_height_m=2.0, peak_period_s=8.0, gamma=3.3)
"""A wind sea whose energy lies inside ``WIDE_FREQUENCIES``."""

WIDE_FREQUENCIES = np.geomspace(0.2, 30.0, 1500)
"""Covers the sea ``SEA`` to better than 1e−6 of its m0 (checked in a test)."""


def make_database(responses=None, *, omega=WIDE_FREQUENCIES, heading_count=12,
                  speeds=(0.0, 2.0, 4.0), centre_of_gravity=(0.0, 0.0, 0.0)):
    """
    Build a RaoDatabase whose RAOs are functions of (speed, β, ω); unnamed responses are 0.

    ``responses`` maps a response name to f(speed (U,1,1), beta (1,B,1), omega (1,1,W)).
    """
    names = MOTION_NAMES + LOAD_NAMES
    heading = 2.0 * math.pi * np.arange(heading_count) / heading_count
    speed = np.asarray(speeds, dtype=float)
    rao = np.zeros((speed.size, heading.size, len(names), omega.size), dtype=complex)
    grids = (speed[:, None, None], heading[None, :, None], np.asarray(omega)[None, None, :])
    for name, function in (responses or {}).items():
        rao[:, :, names.index(name), :] = np.broadcast_to(function(*grids), rao[:, :, 0].shape)
    return RaoDatabase(wave_frequency=np.asarray(omega, dtype=float), heading=heading,
                       speed=speed, response_names=names, rao=rao,
                       centre_of_gravity=np.asarray(centre_of_gravity, dtype=float),
                       metadata={'gravity': GRAVITY_M_S2})


def make_profile(points=None, **settings):
    """Build a profile with one point at O unless others are given; no limits unless given."""
    points = points or (MonitoringPoint('origin', (0.0, 0.0, 0.0), air_gap_m=1.0),)
    settings.setdefault('motion_rms_limits', {})
    return PredictorProfile(name='test', points=tuple(points), **settings)


def constant(value):
    """RAO function with the same complex value everywhere."""
    return lambda speed, beta, omega: np.full(np.broadcast(speed, beta, omega).shape,
                                              complex(value))


def wave_energy(omega, sea_state=SEA):
    """S(ω) Δω on ``omega`` with the code's trapezoid weights."""
    return spectra.wave_spectrum(omega, sea_state) * statistics.trapezoid_weights(omega)


def test_wide_grid_holds_the_sea():
    """The test grid holds the whole sea: the other tests can compare with Hs."""
    fraction = wave_energy(WIDE_FREQUENCIES).sum() / (SEA.significant_wave_height_m ** 2 / 16)
    assert fraction == pytest.approx(1.0, abs=1e-5)


@pytest.mark.parametrize('spreading_s', (None, 2.0, 20.0))
@pytest.mark.parametrize('speed, beta', [(0.0, math.pi), (3.0, 0.3), (4.0, 0.0)])
def test_unit_heave_returns_the_waves_statistics(spreading_s, speed, beta):
    """Heave RAO 1: heave significant amplitude 2√m0 = Hs/2 at any speed and heading."""
    predictor = Predictor(make_database({'heave': constant(1.0)}), make_profile())
    sea = SeaState(SEA.significant_wave_height_m, SEA.peak_period_s, SEA.gamma, spreading_s)
    prediction = predictor.predict(sea, speed, beta)
    assert prediction.ok, prediction.message
    heave = prediction.motions['heave']
    assert heave.significant_amplitude == pytest.approx(sea.significant_wave_height_m / 2.0,
                                                        rel=1e-5)
    assert heave.rms == pytest.approx(sea.significant_wave_height_m / 4.0, rel=1e-5)
    assert heave.unit == 'm'


def test_unit_heave_zero_crossing_period_of_pierson_moskowitz():
    """PM sea, zero speed, heave RAO 1: T_z = Tp (5π/4)^{−1/4} (analytic)."""
    tp = 8.0
    peak = 2.0 * math.pi / tp
    omega = np.geomspace(0.1 * peak, 80.0 * peak, 3000)
    predictor = Predictor(make_database({'heave': constant(1.0)}, omega=omega, heading_count=4,
                                        speeds=(0.0,)), make_profile())
    prediction = predictor.predict(SeaState(3.0, tp, gamma=1.0), 0.0, math.pi)
    assert prediction.ok, prediction.message
    # truncating m2 above 80 ωp loses 2√(5/4)/(√π 80²) = 2e−4 of it: T_z within 1e−4
    assert prediction.motions['heave'].zero_crossing_period_s == pytest.approx(
        tp * (1.25 * math.pi) ** -0.25, rel=3e-4)


def test_following_sea_moments_use_the_encounter_frequency():
    """Following seas at speed: heave m2 = Σ S Δω ω_e², ω_e = ω − ω²U/g negative in part."""
    speed = 4.0
    predictor = Predictor(make_database({'heave': constant(1.0)}), make_profile())
    prediction = predictor.predict(SEA, speed, 0.0)
    omega_e = WIDE_FREQUENCIES - WIDE_FREQUENCIES ** 2 / GRAVITY_M_S2 * speed
    assert omega_e.min() < 0.0
    energy = wave_energy(WIDE_FREQUENCIES)
    heave = prediction.motions['heave']
    assert heave.m2 == pytest.approx(np.sum(energy * omega_e ** 2), rel=1e-12)
    assert heave.m4 == pytest.approx(np.sum(energy * omega_e ** 4), rel=1e-12)
    head = predictor.predict(SEA, speed, math.pi).motions['heave']
    assert head.m2 > heave.m2                               # ω_e = ω + kU in head seas


def test_vertical_acceleration_of_unit_heave_is_its_fourth_moment():
    """a_z = −ω_e² ξ_z: m0 of the acceleration = m4 of the heave (at a database speed)."""
    predictor = Predictor(make_database({'heave': constant(1.0)}), make_profile())
    prediction = predictor.predict(SEA, 2.0, math.pi)
    acceleration = prediction.accelerations['origin']['z']
    assert acceleration.m0 == pytest.approx(prediction.motions['heave'].m4, rel=1e-12)
    assert acceleration.unit == 'm/s^2'


def test_lateral_acceleration_includes_gravity_roll():
    """Roll φ only, point dz above G: a_y = (ω² dz + g) φ (accelerometer reading)."""
    roll, height = 0.05, 3.0
    centre = (0.0, 0.0, 0.5)
    point = MonitoringPoint('mast', (0.0, 0.0, centre[2] + height))
    predictor = Predictor(make_database({'roll': constant(roll)}, centre_of_gravity=centre),
                          make_profile([point]))
    prediction = predictor.predict(SEA, 0.0, 0.5 * math.pi)
    omega = WIDE_FREQUENCIES
    expected = np.sum(wave_energy(omega) * (roll * (omega ** 2 * height + GRAVITY_M_S2)) ** 2)
    assert prediction.accelerations['mast']['y'].m0 == pytest.approx(expected, rel=1e-12)
    assert prediction.accelerations['mast']['z'].m0 == pytest.approx(0.0, abs=1e-30)


def test_longitudinal_and_vertical_acceleration_from_pitch():
    """Pitch θ only (bow down): a_x = −(ω² dz + g) θ, a_z = ω² dx θ at (dx, 0, dz)."""
    pitch, forward, height = 0.02, 12.0, 2.0
    point = MonitoringPoint('bridge', (forward, 0.0, height))
    predictor = Predictor(make_database({'pitch': constant(pitch)}), make_profile([point]))
    prediction = predictor.predict(SEA, 0.0, math.pi)
    omega = WIDE_FREQUENCIES
    energy = wave_energy(omega)
    longitudinal = np.sum(energy * (pitch * (omega ** 2 * height + GRAVITY_M_S2)) ** 2)
    vertical = np.sum(energy * (pitch * omega ** 2 * forward) ** 2)
    assert prediction.accelerations['bridge']['x'].m0 == pytest.approx(longitudinal, rel=1e-12)
    assert prediction.accelerations['bridge']['z'].m0 == pytest.approx(vertical, rel=1e-12)


def test_relative_motion_of_a_fixed_ship_is_the_wave():
    """No motion: the relative motion is the incident wave; Rayleigh slamming probability."""
    air_gap = 1.5
    point = MonitoringPoint('deck', (5.0, 2.0, 4.0), air_gap_m=air_gap)
    predictor = Predictor(make_database(), make_profile([point]))
    prediction = predictor.predict(SEA, 2.0, 2.0)
    relative = prediction.relative_motions['deck']
    wave_m0 = SEA.significant_wave_height_m ** 2 / 16.0
    assert relative.m0 == pytest.approx(wave_m0, rel=1e-5)
    assert relative.unit == 'm'
    assert prediction.slamming_probability['deck'] == pytest.approx(
        math.exp(-air_gap ** 2 / (2.0 * relative.m0)), rel=1e-12)


def test_relative_motion_phase_is_taken_from_the_origin():
    """Heave 1: at x = d, head seas, relative = e^{ikd} − 1, whatever G; 0 at O."""
    forward = 7.0
    points = (MonitoringPoint('bow', (forward, 0.0, 3.0), air_gap_m=1.0),
              MonitoringPoint('centre', (0.0, 0.0, 3.0), air_gap_m=1.0))
    predictor = Predictor(make_database({'heave': constant(1.0)},
                                        centre_of_gravity=(-2.0, 0.0, 1.0)),
                          make_profile(points))
    prediction = predictor.predict(SEA, 0.0, math.pi)
    wave_number = WIDE_FREQUENCIES ** 2 / GRAVITY_M_S2
    expected = np.sum(wave_energy(WIDE_FREQUENCIES) * (2.0 - 2.0 * np.cos(wave_number
                                                                          * forward)))
    assert prediction.relative_motions['bow'].m0 == pytest.approx(expected, rel=1e-12)
    assert prediction.relative_motions['centre'].m0 == pytest.approx(0.0, abs=1e-30)
    assert prediction.slamming_probability['centre'] == 0.0


def test_points_without_air_gap_have_no_relative_motion():
    """A point without wet deck below gets accelerations only."""
    point = MonitoringPoint('mast', (0.0, 0.0, 10.0), air_gap_m=None)
    prediction = Predictor(make_database({'heave': constant(1.0)}),
                           make_profile([point])).predict(SEA, 0.0, math.pi)
    assert set(prediction.accelerations) == {'mast'}
    assert prediction.relative_motions == {}
    assert prediction.slamming_probability == {}


def test_long_crested_heading_is_linear_between_database_headings():
    """Roll RAO sin β on 30° steps: at β = 100°, |H|² = (2/3)·1 + (1/3)·0.75."""
    database = make_database({'heave': constant(1.0),
                              'roll': lambda speed, beta, omega: np.sin(beta) + 0 * omega})
    prediction = Predictor(database, make_profile()).predict(SEA, 0.0, math.radians(100.0))
    ratio = prediction.motions['roll'].m0 / prediction.motions['heave'].m0
    assert ratio == pytest.approx(2.0 / 3.0 + 0.75 / 3.0, rel=1e-12)


@pytest.mark.parametrize('spreading_s', (1.0, 4.0, 30.0))
def test_spread_sea_matches_the_analytic_directional_mean(spreading_s):
    """Roll RAO sin β in a cos-2s sea about β0: E[sin²] = (1 − cos 2β0 E[cos 2θ])/2."""
    mean_direction = math.radians(60.0)
    database = make_database({'heave': constant(1.0),
                              'roll': lambda speed, beta, omega: np.sin(beta) + 0 * omega},
                             omega=np.linspace(0.4, 2.0, 30), heading_count=360,
                             speeds=(0.0,))
    sea = SeaState(2.0, 8.0, spreading_s=spreading_s)
    prediction = Predictor(database, make_profile(minimum_energy_fraction=0.5)).predict(
        sea, 0.0, mean_direction)
    assert prediction.ok, prediction.message
    cos_two = spreading_s * (spreading_s - 1.0) / ((spreading_s + 1.0) * (spreading_s + 2.0))
    expected = 0.5 * (1.0 - math.cos(2.0 * mean_direction) * cos_two)
    ratio = prediction.motions['roll'].m0 / prediction.motions['heave'].m0
    assert ratio == pytest.approx(expected, abs=2e-4)


def test_speed_interpolation_is_linear_in_squared_modulus():
    """Heave RAO 1 + U at the database speeds: at U = 0.5 (between 0 and 2), |H|² = 1.75."""
    database = make_database({'heave': lambda speed, beta, omega: 1.0 + 0.5 * speed + 0 * omega})
    prediction = Predictor(database, make_profile()).predict(SEA, 0.5, 0.5 * math.pi)
    wave_m0 = np.sum(wave_energy(WIDE_FREQUENCIES))
    assert prediction.motions['heave'].m0 == pytest.approx(
        (0.75 * 1.0 + 0.25 * 4.0) * wave_m0, rel=1e-12)


def test_heading_is_periodic_and_reported_wrapped():
    """β and β + 2π give the same prediction; the inputs carry β in [0, 2π)."""
    predictor = Predictor(make_database({'roll': lambda u, beta, omega: np.sin(beta) + 0 * omega,
                                         'heave': constant(0.5)}), make_profile())
    first = predictor.predict(SEA, 1.0, 1.0)
    second = predictor.predict(SEA, 1.0, 1.0 + 2.0 * math.pi)
    third = predictor.predict(SEA, 1.0, 1.0 - 4.0 * math.pi)
    assert second.inputs['beta_rad'] == pytest.approx(1.0)
    for other in (second, third):
        assert other.motions['roll'].m0 == pytest.approx(first.motions['roll'].m0, rel=1e-12)


def test_port_starboard_mirror():
    """Roll ∝ sin β (antisymmetric) at β and 2π − β: the same statistics."""
    predictor = Predictor(make_database({'roll': lambda u, beta, omega: np.sin(beta) + 0 * omega}),
                          make_profile())
    sea = SeaState(2.0, 8.0, spreading_s=6.0)
    starboard = predictor.predict(sea, 2.0, 1.1).motions['roll']
    port = predictor.predict(sea, 2.0, 2.0 * math.pi - 1.1).motions['roll']
    assert port.m0 == pytest.approx(starboard.m0, rel=1e-9)


def full_profile():
    """Three points with every limit, roll and pitch limits, every design load."""
    points = tuple(MonitoringPoint(name, position, air_gap_m=1.2,
                                   vertical_acceleration_rms_limit_m_s2=1.5,
                                   lateral_acceleration_rms_limit_m_s2=0.8,
                                   slamming_probability_limit=0.03)
                   for name, position in (('bridge', (10.0, 0.0, 5.0)),
                                          ('laboratory', (-2.0, 1.0, 3.0)),
                                          ('working_deck', (-16.0, -1.0, 2.5))))
    return make_profile(points, motion_rms_limits={'roll': math.radians(6.0),
                                                   'pitch': math.radians(3.0)},
                        design_loads=dict.fromkeys(LOAD_NAMES, 1e6))


def full_database():
    """Every response non-zero and frequency dependent."""
    def resonance(scale):
        return lambda speed, beta, omega: scale * (np.cos(beta) + 1.5j * np.sin(beta)) / (
            1.0 - (omega / 1.2) ** 2 + 0.3j * omega)
    responses = {name: resonance(0.1) for name in MOTION_NAMES}
    responses.update({name: resonance(3e5) for name in LOAD_NAMES})
    return make_database(responses, centre_of_gravity=(0.5, 0.0, 1.0))


def test_prediction_holds_every_response_and_check():
    """Names and units of all outputs; each check reads the statistic it names."""
    predictor = Predictor(full_database(), full_profile())
    prediction = predictor.predict(SeaState(2.0, 8.0, spreading_s=10.0), 3.0, 2.5)
    assert prediction.ok and prediction.message == 'ok'
    assert tuple(prediction.motions) == MOTION_NAMES
    assert tuple(prediction.loads) == LOAD_NAMES
    assert {name: item.unit for name, item in prediction.motions.items()} == {
        'sway': 'm', 'heave': 'm', 'roll': 'rad', 'pitch': 'rad', 'yaw': 'rad'}
    assert prediction.loads['split_moment'].unit == 'N*m'
    assert prediction.loads['split_force'].unit == 'N'
    assert set(prediction.accelerations) == {'bridge', 'laboratory', 'working_deck'}
    assert all(tuple(axes) == ('x', 'y', 'z') for axes in prediction.accelerations.values())
    checks = {check.name: check for check in prediction.checks}
    assert checks['roll_rms'].value == prediction.motions['roll'].rms
    assert checks['pitch_rms'].value == prediction.motions['pitch'].rms
    assert checks['bridge.vertical_acceleration_rms'].value == (
        prediction.accelerations['bridge']['z'].rms)
    assert checks['laboratory.lateral_acceleration_rms'].value == (
        prediction.accelerations['laboratory']['y'].rms)
    assert checks['working_deck.slamming_probability'].value == (
        prediction.slamming_probability['working_deck'])
    assert checks['split_moment_mpm'].value == (
        prediction.loads['split_moment'].most_probable_maximum)
    assert len(checks) == 2 + 3 * 3 + len(LOAD_NAMES)
    for check in prediction.checks:
        assert check.ratio == pytest.approx(check.value / check.limit, rel=1e-15)
        assert check.level == predictor_module.criteria.level_for_ratio(check.ratio)
    assert prediction.inputs['speed_m_s'] == 3.0
    assert prediction.inputs['energy_fraction'] == pytest.approx(1.0, abs=1e-5)


def test_statistics_fields_are_consistent():
    """Each ResponseStatistics is the statistics of its own moments."""
    prediction = Predictor(full_database(), full_profile()).predict(SEA, 2.0, 2.0)
    exposure = full_profile().exposure_time_s
    for item in prediction.motions.values():
        assert item.rms == pytest.approx(math.sqrt(item.m0), rel=1e-15)
        assert item.significant_amplitude == pytest.approx(2.0 * item.rms, rel=1e-15)
        assert item.zero_crossing_period_s == pytest.approx(
            2.0 * math.pi * math.sqrt(item.m0 / item.m2), rel=1e-14)
        assert item.most_probable_maximum == pytest.approx(
            float(statistics.most_probable_maximum(item.m0, item.m2, exposure)), rel=1e-14)


@pytest.mark.parametrize('target_ratio, level', [(0.5, 'OK'), (0.9, 'WARN'), (1.2, 'ERROR')])
def test_check_levels_follow_the_limit(target_ratio, level):
    """A roll limit set from the predicted roll gives the expected band."""
    database = full_database()
    roll = Predictor(database, make_profile()).predict(SEA, 1.0, 1.0).motions['roll'].rms
    profile = make_profile(motion_rms_limits={'roll': roll / target_ratio})
    check = Predictor(database, profile).predict(SEA, 1.0, 1.0).checks[0]
    assert (check.name, check.level) == ('roll_rms', level)
    assert check.ratio == pytest.approx(target_ratio, rel=1e-12)


BAD_INPUTS = [
    (SeaState(math.nan, 8.0), 1.0, 1.0, 'Hs'),
    (SeaState(-2.0, 8.0), 1.0, 1.0, 'Hs'),
    (SeaState(0.0, 8.0), 1.0, 1.0, 'Hs'),
    (SeaState(99.0, 8.0), 1.0, 1.0, 'Hs'),
    (SeaState(2.0, math.inf), 1.0, 1.0, 'Tp'),
    (SeaState(2.0, 0.0), 1.0, 1.0, 'Tp'),
    (SeaState(2.0, 300.0), 1.0, 1.0, 'Tp'),
    (SeaState(2.0, 8.0, gamma=0.2), 1.0, 1.0, 'gamma'),
    (SeaState(2.0, 8.0, gamma=math.nan), 1.0, 1.0, 'gamma'),
    (SeaState(2.0, 8.0, spreading_s=0.0), 1.0, 1.0, 'spreading'),
    (SeaState(2.0, 8.0, spreading_s=math.nan), 1.0, 1.0, 'spreading'),
    (None, 1.0, 1.0, 'SeaState'),
    ([2.0, 8.0], 1.0, 1.0, 'SeaState'),
    (SEA, math.nan, 1.0, 'speed'),
    (SEA, math.inf, 1.0, 'speed'),
    (SEA, -0.5, 1.0, 'outside the database range'),
    (SEA, 4.5, 1.0, 'outside the database range'),
    (SEA, '2.0', 1.0, 'speed'),
    (SEA, None, 1.0, 'speed'),
    (SEA, True, 1.0, 'speed'),
    (SEA, np.float32(math.nan), 1.0, 'speed'),
    (SEA, 1.0, math.nan, 'beta'),
    (SEA, 1.0, -math.inf, 'beta'),
    (SEA, 1.0, None, 'beta'),
    (SeaState(2.0, 29.0), 1.0, 1.0, 'database wave frequencies'),
]


@pytest.mark.parametrize('sea_state, speed, beta, reason', BAD_INPUTS)
def test_bad_inputs_give_ok_false_with_the_reason(sea_state, speed, beta, reason):
    """Never an exception: ok=False, a message that says what is wrong, nothing else."""
    database = make_database({'heave': constant(1.0)},
                             omega=np.linspace(0.3, 3.0, 60))
    predictor = Predictor(database, make_profile())
    prediction = predictor.predict(sea_state, speed, beta)
    assert prediction.ok is False
    assert reason in prediction.message
    assert prediction.motions == {} and prediction.checks == ()
    assert prediction.inputs['sea_state'] is sea_state
    # and the predictor still answers good input afterwards
    assert predictor.predict(SeaState(2.0, 8.0), 1.0, 1.0).ok


def test_speed_at_the_range_ends_is_accepted():
    """The first and last database speeds (and float noise beyond them) are usable."""
    predictor = Predictor(make_database({'heave': constant(1.0)}), make_profile())
    assert predictor.speed_range_m_s == (0.0, 4.0)
    for speed in (0.0, 4.0, 4.0 + 1e-12, -1e-12, np.float32(2.5), np.float64(1.0), 3):
        assert predictor.predict(SEA, speed, 1.0).ok


def test_partly_covered_sea_is_noted():
    """A sea partly outside the database frequencies is used, with a note on the share."""
    predictor = Predictor(make_database({'heave': constant(1.0)},
                                        omega=np.linspace(0.65, 3.0, 60)), make_profile())
    prediction = predictor.predict(SEA, 1.0, 1.0)
    assert prediction.ok
    assert 'outside the database frequencies' in prediction.message
    assert 0.8 < prediction.inputs['energy_fraction'] < 0.99


def test_single_speed_database():
    """A database with one speed predicts at exactly that speed and refuses others."""
    predictor = Predictor(make_database({'heave': constant(1.0)}, speeds=(0.0,)),
                          make_profile())
    assert predictor.predict(SEA, 0.0, 1.0).ok
    assert not predictor.predict(SEA, 0.1, 1.0).ok


def with_field(database, **changes):
    """Copy ``database`` with some fields replaced."""
    fields = dict(database.__dict__)
    fields.update(changes)
    return RaoDatabase(**fields)


@pytest.mark.parametrize('change, reason', [
    ({'heading': np.array([0.0, 1.0, 2.5, 4.0])}, 'uniform'),
    ({'wave_frequency': np.linspace(2.0, 0.1, 12)}, 'ascending'),
    ({'speed': np.array([1.0, 0.0])}, 'speed'),
    ({'response_names': ('heave',) * 10}, 'lacks the motions'),
])
def test_unusable_database_is_refused(change, reason):
    """Grids and responses the predictor cannot use raise ValueError at construction."""
    database = make_database(omega=np.linspace(0.1, 2.0, 12), heading_count=4,
                             speeds=(0.0, 1.0))
    with pytest.raises(ValueError, match=reason):
        Predictor(with_field(database, **change), make_profile())


def test_database_with_nan_is_refused():
    """A NaN anywhere in the RAOs is a start-up error."""
    database = make_database(omega=np.linspace(0.1, 2.0, 12), heading_count=4)
    rao = database.rao.copy()
    rao[0, 1, 2, 3] = np.nan
    with pytest.raises(ValueError, match='NaN'):
        Predictor(with_field(database, rao=rao), make_profile())


def test_design_load_missing_from_database_is_refused():
    """A profile limit on a load the database lacks is a start-up error naming it."""
    database = make_database(omega=np.linspace(0.1, 2.0, 12), heading_count=4)
    names = MOTION_NAMES + ('split_force',)
    smaller = with_field(database, response_names=names, rao=database.rao[:, :, :6])
    with pytest.raises(ValueError, match='split_moment'):
        Predictor(smaller, make_profile(design_loads={'split_moment': 1.0}))


def test_duplicate_point_names_are_refused():
    """Point names key the outputs: they must be unique."""
    points = [MonitoringPoint('a', (0.0, 0.0, 0.0)), MonitoringPoint('a', (1.0, 0.0, 0.0))]
    with pytest.raises(ValueError, match='unique'):
        Predictor(make_database(heading_count=4), make_profile(points))


@pytest.mark.parametrize('name', SHIPPED_PROFILES)
def test_shipped_profiles_build_a_predictor(name):
    """The shipped profiles fit a database with every motion and load."""
    profile = load_profile(PROJECT_ROOT / 'config' / 'profiles' / name)
    prediction = Predictor(full_database(), profile).predict(SEA, 1.0, 2.0)
    assert prediction.ok, prediction.message
    assert set(prediction.accelerations) == {'bridge', 'laboratory', 'working_deck'}
    assert len(prediction.checks) == 1 + 3 * 3 + 3


@pytest.mark.parametrize('name, sea_state', [
    ('tw1', SeaState(0.08, 1.6, spreading_s=10.0)),                 # tank sea, λp ≈ L
    ('research_catamaran_40m', SeaState(2.5, 8.0, spreading_s=10.0)),
])
def test_shipped_databases_predict(name, sea_state):
    """Each shipped database with its profile predicts finite statistics in its own sea."""
    database_path = PROJECT_ROOT / 'config' / 'databases' / f'{name}.npz'
    if not database_path.exists():
        pytest.skip(f'{database_path} not built')
    from twinhull_ros.rao.database import load_database

    predictor = Predictor(load_database(database_path),
                          load_profile(PROJECT_ROOT / 'config' / 'profiles' / f'{name}.yaml'))
    low, high = predictor.speed_range_m_s
    prediction = predictor.predict(sea_state, 0.5 * (low + high), 0.8 * math.pi)
    assert prediction.ok, prediction.message
    values = [item.m0 for item in prediction.motions.values()]
    values += [item.m0 for item in prediction.loads.values()]
    assert all(math.isfinite(value) and value >= 0.0 for value in values)
    assert prediction.motions['heave'].m0 > 0.0
    assert prediction.inputs['energy_fraction'] > 0.95


def test_new_sea_state_replaces_the_kept_frequency_sums():
    """Predicting sea A then B gives B's answer (the per-sea-state cache is refreshed)."""
    database = full_database()
    kept = Predictor(database, full_profile())
    first = SeaState(2.0, 8.0, spreading_s=10.0)
    second = SeaState(3.0, 6.0, gamma=1.5)
    kept.predict(first, 1.0, 2.0)
    again = kept.predict(second, 1.0, 2.0)
    fresh = Predictor(database, full_profile()).predict(second, 1.0, 2.0)
    assert again == fresh
    assert again.motions['heave'].m0 != kept.predict(first, 1.0, 2.0).motions['heave'].m0


def test_outputs_are_ordinary_dataclass_instances():
    """The fast-built statistics and checks equal the same values built the normal way."""
    prediction = Predictor(full_database(), full_profile()).predict(SEA, 1.0, 2.0)
    heave = prediction.motions['heave']
    assert heave == predictor_module.ResponseStatistics(**vars(heave))
    assert hash(heave) == hash(predictor_module.ResponseStatistics(**vars(heave)))
    check = prediction.checks[0]
    assert check == predictor_module.criteria.CriterionCheck(**vars(check))
    assert prediction == predictor_module.Prediction(**vars(prediction))
    with pytest.raises(AttributeError):
        heave.m0 = 1.0


def test_encounter_expansion_equals_direct_powers():
    """The binomial table reproduces ω_e^n = (ω − aω²)^n for n = 0, 2, 4."""
    omega = np.linspace(0.1, 9.0, 50)
    for a in (-0.7, 0.0, 0.3, 1.9):
        powers = (-a) ** predictor_module._SPEED_FACTOR_ORDERS
        coefficients = (powers @ predictor_module._ENCOUNTER_EXPANSION).reshape(3, -1)
        frequency = omega[None, :] ** np.array(predictor_module.FREQUENCY_POWERS)[:, None]
        for row, order in enumerate((0, 2, 4)):
            np.testing.assert_allclose(coefficients[row] @ frequency,
                                       (omega - a * omega ** 2) ** order, rtol=1e-12,
                                       atol=1e-12)


def test_relative_motion_vanishes_where_the_ship_follows_the_wave():
    """
    Heave equal to the incident wave at x = d (e^{−ikd cos β}): no relative motion there.

    Pins the sign of the wave phase by position (docs/conventions.md: the wave travels
    along β, e^{i(ωt − kx cos β − ky sin β)}); at O the relative motion is 1 − that.
    """
    forward = 6.0

    def wave_at_bow(speed, beta, omega):
        return np.exp(-1j * omega ** 2 / GRAVITY_M_S2 * forward * np.cos(beta)) + 0 * speed

    points = (MonitoringPoint('bow', (forward, 0.0, 3.0), air_gap_m=1.0),
              MonitoringPoint('centre', (0.0, 0.0, 3.0), air_gap_m=1.0))
    predictor = Predictor(make_database({'heave': wave_at_bow}), make_profile(points))
    for beta in (math.pi, 5.0 * math.pi / 6.0, 0.0):            # database headings
        prediction = predictor.predict(SEA, 0.0, beta)
        assert prediction.relative_motions['bow'].m0 == pytest.approx(0.0, abs=1e-20)
        wave_number = WIDE_FREQUENCIES ** 2 / GRAVITY_M_S2
        expected = np.sum(wave_energy(WIDE_FREQUENCIES) * np.abs(
            1.0 - np.exp(-1j * wave_number * forward * math.cos(beta))) ** 2)
        assert prediction.relative_motions['centre'].m0 == pytest.approx(expected, rel=1e-9)


def test_broadest_spreading_at_every_heading_offset():
    """Spreading s = 1 spans nearly the full circle: any mean direction fits the tables."""
    predictor = Predictor(make_database({'heave': constant(1.0)}, heading_count=7,
                                        omega=np.linspace(0.3, 3.0, 40)), make_profile())
    sea = SeaState(2.0, 8.0, spreading_s=1.0)
    reference = predictor.predict(sea, 0.0, 0.0).motions['heave'].m0
    step = 2.0 * math.pi / 7
    for beta in np.concatenate([np.arange(7) * step + offset
                                for offset in (-1e-12, 0.0, 1e-12, 0.5 * step)]):
        prediction = predictor.predict(sea, 0.0, float(beta))
        assert prediction.ok, prediction.message
        assert prediction.motions['heave'].m0 == pytest.approx(reference, rel=1e-12)


@pytest.mark.parametrize('spreading_s', (1.0, 3.0, 10.0, 60.0))
def test_spread_window_equals_interpolating_each_direction(spreading_s):
    """The tabulated window weights equal each direction's linear interpolation."""
    heading_count = 24
    predictor = Predictor(make_database({'heave': constant(1.0)}, heading_count=heading_count,
                                        omega=np.linspace(0.3, 3.0, 20)), make_profile())
    step = 2.0 * math.pi / heading_count
    offsets, weights = spectra.spreading_directions(spreading_s, DEFAULT_DIRECTIONS)
    for beta in np.concatenate([np.linspace(0.0, 2.0 * math.pi, 97), [3 * step, 1e-14]]):
        start, window = predictor._direction_weights(float(beta), spreading_s)
        expected = np.zeros(heading_count)
        for offset, weight in zip(offsets, weights):
            position = (beta + offset) / step
            lower = math.floor(position)
            expected[lower % heading_count] += weight * (1.0 - (position - lower))
            expected[(lower + 1) % heading_count] += weight * (position - lower)
        folded = np.zeros(heading_count)
        np.add.at(folded, (start + np.arange(window.size)) % heading_count, window)
        np.testing.assert_allclose(folded, expected, rtol=0.0, atol=1e-14)


DEFAULT_DIRECTIONS = predictor_module.DEFAULT_SPREADING_DIRECTIONS


def test_lazy_views_equal_plain_dicts_of_the_same_statistics():
    """Views compare, iterate and print as the dicts of the objects they build."""
    prediction = Predictor(full_database(), full_profile()).predict(
        SeaState(2.0, 8.0, spreading_s=10.0), 3.0, 2.5)
    motions = dict(prediction.motions)
    assert prediction.motions == motions and motions == prediction.motions
    assert 'heave' in prediction.motions and 'surge' not in prediction.motions
    assert prediction.motions.get('surge') is None
    assert prediction.motions['heave'] is prediction.motions['heave']     # built once
    assert repr(prediction.motions) == repr(motions)
    nested = {point: dict(axes) for point, axes in prediction.accelerations.items()}
    assert prediction.accelerations == nested
    assert predictor_module.significant_amplitudes(prediction.loads, LOAD_NAMES + ('x',)) == [
        prediction.loads[name].significant_amplitude for name in LOAD_NAMES] + [0.0]
    assert predictor_module.significant_amplitudes(dict(prediction.loads), LOAD_NAMES) == [
        prediction.loads[name].significant_amplitude for name in LOAD_NAMES]
    checks = tuple(prediction.checks)
    assert prediction.checks == checks and checks == prediction.checks
    assert prediction.checks[1:] == checks[1:]
    assert prediction.check_levels == tuple(check.level for check in checks)
    assert predictor_module.Prediction(ok=True, message='', checks=checks).check_levels == (
        prediction.check_levels)


def test_checks_are_evaluated_once_and_only_when_read(monkeypatch):
    """Criteria are deferred (the node reads them after publishing the outputs)."""
    predictor = Predictor(full_database(), full_profile())
    calls = []
    evaluate = predictor._evaluate_checks

    def counted(*arguments):
        calls.append(arguments)
        return evaluate(*arguments)
    monkeypatch.setattr(predictor, '_evaluate_checks', counted)
    prediction = predictor.predict(SeaState(2.0, 8.0, spreading_s=10.0), 3.0, 2.5)
    assert prediction.ok and len(prediction.checks) > 0
    assert calls == []
    levels = prediction.check_levels
    assert len(calls) == 1
    assert tuple(check.level for check in prediction.checks) == levels
    assert prediction.checks[0].ratio == pytest.approx(
        prediction.checks[0].value / prediction.checks[0].limit)
    assert len(calls) == 1


def test_scalar_statistics_equal_the_array_functions():
    """Period and most probable maximum of one response, as the vectorised functions."""
    exposure = 1800.0
    for m0, m2 in ((0.5, 2.0), (1.5, 0.2), (9.0, 1e-9), (0.0, 0.0), (0.0, 1.0), (2.0, 0.0),
                   (1e-300, 1.0)):
        table = statistics.response_statistics(np.array([[m0], [m2], [0.0]]), exposure)
        assert statistics.zero_crossing_period_s(m0, m2) == pytest.approx(table[5, 0],
                                                                          rel=1e-14)
        assert statistics.most_probable_maximum_value(m0, m2, exposure) == pytest.approx(
            table[6, 0], rel=1e-14)
    # negative round-off in m2 counts no cycles: the single-amplitude value √m0
    assert statistics.most_probable_maximum_value(4.0, -1e-20, exposure) == 2.0


def test_kept_sea_state_terms_are_used_only_for_an_equal_sea():
    """Another sea state object with other values is never answered from the kept terms."""
    database = full_database()
    kept = Predictor(database, full_profile())
    first = SeaState(2.0, 8.0, spreading_s=10.0)
    kept.predict(first, 1.0, 2.0)
    others = (SeaState(2.0, 8.0, spreading_s=11.0), SeaState(2.0 + 1e-9, 8.0, spreading_s=10.0))
    for other in others:
        fresh = Predictor(database, full_profile()).predict(other, 1.0, 2.0)
        assert kept.predict(other, 1.0, 2.0) == fresh
    equal_copy = SeaState(2.0, 8.0, spreading_s=10.0)
    assert kept.predict(equal_copy, 1.0, 2.0) == kept.predict(first, 1.0, 2.0)
