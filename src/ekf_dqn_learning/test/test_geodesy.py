import math

import pytest

from ekf_dqn_learning.geodesy import (WGS84_A, WGS84_B, WGS84_E2, EnuFrame, ecef_to_geodetic,
                                      geodetic_to_ecef)


def test_ecef_of_equator_and_pole_are_the_ellipsoid_axes():
    assert geodetic_to_ecef(0.0, 0.0, 0.0) == pytest.approx((WGS84_A, 0.0, 0.0), abs=1e-9)
    assert geodetic_to_ecef(0.0, 90.0, 10.0) == pytest.approx((0.0, WGS84_A + 10.0, 0.0),
                                                              abs=1e-9)
    assert geodetic_to_ecef(90.0, 0.0, 0.0) == pytest.approx((0.0, 0.0, WGS84_B), abs=1e-6)
    assert WGS84_B == pytest.approx(6356752.314245, abs=1e-6)


def test_ecef_at_45_degrees_matches_closed_form():
    prime_vertical = WGS84_A / math.sqrt(1.0 - WGS84_E2 / 2.0)
    x, y, z = geodetic_to_ecef(45.0, 45.0, 100.0)
    horizontal = (prime_vertical + 100.0) * math.sqrt(0.5)
    assert x == pytest.approx(horizontal * math.sqrt(0.5), abs=1e-6)
    assert y == pytest.approx(horizontal * math.sqrt(0.5), abs=1e-6)
    assert z == pytest.approx((prime_vertical * (1 - WGS84_E2) + 100.0) * math.sqrt(0.5),
                              abs=1e-6)


@pytest.mark.parametrize('lat', [-89.9, -45.0, -12.3, 0.0, 0.5, 38.7, 60.0, 89.99])
@pytest.mark.parametrize('lon', [-179.0, -60.5, 0.0, 9.1, 120.0])
@pytest.mark.parametrize('alt', [-50.0, 0.0, 1234.5])
def test_geodetic_ecef_round_trip(lat, lon, alt):
    back = ecef_to_geodetic(*geodetic_to_ecef(lat, lon, alt))
    assert back[0] == pytest.approx(lat, abs=1e-10)
    assert back[1] == pytest.approx(lon, abs=1e-10)
    assert back[2] == pytest.approx(alt, abs=1e-5)


def test_pole_inverse():
    lat, _, alt = ecef_to_geodetic(0.0, 0.0, WGS84_B + 5.0)
    assert lat == 90.0 and alt == pytest.approx(5.0)


def test_enu_small_offsets_follow_the_radii_of_curvature():
    lat0, lon0 = -22.9, -43.2
    frame = EnuFrame(lat0, lon0, 10.0)
    assert frame.from_geodetic(lat0, lon0, 10.0) == pytest.approx((0, 0, 0), abs=1e-9)
    s2 = math.sin(math.radians(lat0)) ** 2
    meridian = WGS84_A * (1 - WGS84_E2) / (1 - WGS84_E2 * s2) ** 1.5
    prime_vertical = WGS84_A / math.sqrt(1 - WGS84_E2 * s2)
    d = 1e-5  # degrees, ~1.1 m
    east, north, up = frame.from_geodetic(lat0 + d, lon0, 10.0)
    assert north == pytest.approx((meridian + 10.0) * math.radians(d), rel=1e-6)
    assert abs(east) < 1e-9 and up < 0.0 and up > -1e-6  # the surface curves away, below
    east, north, up = frame.from_geodetic(lat0, lon0 + d, 10.0)
    expected = (prime_vertical + 10.0) * math.cos(math.radians(lat0)) * math.radians(d)
    assert east == pytest.approx(expected, rel=1e-6)
    assert abs(north) < 1e-6
    _, _, up = frame.from_geodetic(lat0, lon0, 12.5)
    assert up == pytest.approx(2.5, abs=1e-9)


def test_enu_round_trip_over_a_room():
    frame = EnuFrame(49.8728, 8.6512, 144.0)
    for east, north in [(0.0, 0.0), (5.0, -3.0), (-12.5, 7.25), (100.0, 100.0)]:
        lat, lon, alt = frame.to_geodetic(east, north, 0.0)
        back = frame.from_geodetic(lat, lon, alt)
        assert back == pytest.approx((east, north, 0.0), abs=1e-6)


def test_the_committed_wgs84_fixture_is_what_proj_gives_today():
    # The C++ nodes are tested against this file (tests/fixtures/wgs84_enu.yaml): it must be
    # exactly what scripts/make_geodesy_fixture.py writes with this geodesy.
    import importlib.util
    import os
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..')
    spec = importlib.util.spec_from_file_location(
        'make_geodesy_fixture', os.path.join(root, 'scripts', 'make_geodesy_fixture.py'))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    with open(module.OUT) as stream:
        assert stream.read() == module.text()


def test_enu_round_trip_over_ten_kilometres_to_a_micrometre():
    frame = EnuFrame(40.4168, -3.7038, 650.0)
    for east, north, up in [(5000.0, -5000.0, 120.0), (-5000.0, 5000.0, -50.0), (3.2, 1.1, 0.5)]:
        back = frame.from_geodetic(*frame.to_geodetic(east, north, up))
        assert back == pytest.approx((east, north, up), abs=1e-6)
