#!/usr/bin/env python3
"""Writes tests/fixtures/wgs84_enu.yaml: WGS84 points and their ENU coordinates about the
project's datum (config/datum.yaml), computed with PROJ (the learner's geodesy). The C++
nodes' MRPT conversions (simulator, EKF) are tested against it to a millimetre: a 41 x 41
grid over the track (+-20 m) and an 11 x 11 grid over a 10 km square, at several heights.
"""
import os
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src', 'ekf_dqn_learning', 'src'))
from ekf_dqn_learning.geodesy import EnuFrame  # noqa: E402

OUT = os.path.join(ROOT, 'tests', 'fixtures', 'wgs84_enu.yaml')


def grid(half, n, heights):
    step = 2.0 * half / (n - 1)
    for i in range(n):
        for j in range(n):
            for up in heights:
                yield -half + i * step, -half + j * step, up


def fixture():
    with open(os.path.join(ROOT, 'config', 'datum.yaml')) as stream:
        d = yaml.safe_load(stream)['datum']
    frame = EnuFrame(d['latitude'], d['longitude'], d['altitude'])
    sets = {'track': grid(20.0, 41, (0.5,)), 'square_10km': grid(5000.0, 11, (-50.0, 0.0, 120.0))}
    out = {'datum': [d['latitude'], d['longitude'], d['altitude']], 'tolerance_m': 0.001}
    for name, points in sets.items():
        rows = []
        for east, north, up in points:
            lat, lon, alt = frame.to_geodetic(east, north, up)
            rows.append([round(lat, 12), round(lon, 12), round(alt, 6)]
                        + [round(v, 6) for v in frame.from_geodetic(lat, lon, alt)])
        out[name] = rows
    return out


def text():
    return ('# Made by scripts/make_geodesy_fixture.py (PROJ through pyproj); do not edit.\n'
            '# Each row: latitude deg, longitude deg, ellipsoidal height m, east, north, up m\n'
            '# about `datum` (config/datum.yaml).\n'
            + yaml.safe_dump(fixture(), default_flow_style=None, width=200))


def main():
    with open(OUT, 'w') as stream:
        stream.write(text())
    print('wrote %s' % OUT)


if __name__ == '__main__':
    main()
