"""WGS84 geodetic <-> ECEF <-> local ENU, exact (no flat-earth approximation).

The GPS fix arrives as latitude/longitude/altitude around the world's datum; the `map`
frame is ENU with its origin at that datum (REP-105), so x = east, y = north in metres.
"""

import math

import numpy as np

WGS84_A = 6378137.0                      # semi-major axis, m
WGS84_F = 1.0 / 298.257223563            # flattening
WGS84_B = WGS84_A * (1.0 - WGS84_F)      # semi-minor axis, m
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)     # first eccentricity squared
WGS84_EP2 = WGS84_E2 / (1.0 - WGS84_E2)  # second eccentricity squared


def geodetic_to_ecef(latitude_deg, longitude_deg, altitude_m):
    """ECEF (x, y, z) in metres of a WGS84 point given in degrees and ellipsoidal metres."""
    lat = math.radians(latitude_deg)
    lon = math.radians(longitude_deg)
    sin_lat = math.sin(lat)
    prime_vertical = WGS84_A / math.sqrt(1.0 - WGS84_E2 * sin_lat * sin_lat)
    horizontal = (prime_vertical + altitude_m) * math.cos(lat)
    return (horizontal * math.cos(lon),
            horizontal * math.sin(lon),
            (prime_vertical * (1.0 - WGS84_E2) + altitude_m) * sin_lat)


def ecef_to_geodetic(x, y, z):
    """Inverse of geodetic_to_ecef: (latitude_deg, longitude_deg, altitude_m).

    Bowring's start value refined by Newton-like fixed-point steps; converges to far below
    a micrometre for any point near the Earth's surface.
    """
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    if p < 1e-9:  # on the polar axis latitude is +-90 and the iteration would divide by p
        lat = math.copysign(math.pi / 2.0, z)
        return math.degrees(lat), math.degrees(lon), abs(z) - WGS84_B
    theta = math.atan2(z * WGS84_A, p * WGS84_B)
    lat = math.atan2(z + WGS84_EP2 * WGS84_B * math.sin(theta) ** 3,
                     p - WGS84_E2 * WGS84_A * math.cos(theta) ** 3)
    for _ in range(5):
        sin_lat = math.sin(lat)
        prime_vertical = WGS84_A / math.sqrt(1.0 - WGS84_E2 * sin_lat * sin_lat)
        altitude = p / math.cos(lat) - prime_vertical
        lat = math.atan2(z, p * (1.0 - WGS84_E2 * prime_vertical / (prime_vertical + altitude)))
    sin_lat = math.sin(lat)
    prime_vertical = WGS84_A / math.sqrt(1.0 - WGS84_E2 * sin_lat * sin_lat)
    altitude = p / math.cos(lat) - prime_vertical
    return math.degrees(lat), math.degrees(lon), altitude


class EnuFrame:
    """Local east-north-up frame tangent to the ellipsoid at a datum."""

    def __init__(self, latitude_deg, longitude_deg, altitude_m=0.0):
        self.datum = (float(latitude_deg), float(longitude_deg), float(altitude_m))
        self._origin = np.array(geodetic_to_ecef(*self.datum))
        lat = math.radians(latitude_deg)
        lon = math.radians(longitude_deg)
        sl, cl = math.sin(lat), math.cos(lat)
        so, co = math.sin(lon), math.cos(lon)
        # Rows are the east, north and up unit vectors expressed in ECEF.
        self._rotation = np.array([[-so, co, 0.0],
                                   [-sl * co, -sl * so, cl],
                                   [cl * co, cl * so, sl]])

    @classmethod
    def from_config(cls, config):
        """The frame of features.gps_datum; it must equal the world file's datum."""
        datum = config['features']['gps_datum']
        return cls(datum['latitude'], datum['longitude'], datum['altitude'])

    def from_geodetic(self, latitude_deg, longitude_deg, altitude_m=0.0):
        """(east, north, up) in metres of a WGS84 point."""
        ecef = np.array(geodetic_to_ecef(latitude_deg, longitude_deg, altitude_m))
        east, north, up = self._rotation @ (ecef - self._origin)
        return float(east), float(north), float(up)

    def to_geodetic(self, east, north, up=0.0):
        """(latitude_deg, longitude_deg, altitude_m) of a local ENU point."""
        ecef = self._origin + self._rotation.T @ np.array([east, north, up], dtype=float)
        return ecef_to_geodetic(*ecef)
