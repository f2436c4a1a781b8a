"""WGS84 geodetic <-> ECEF <-> local ENU through PROJ (Debian's python3-pyproj), exact (no
flat-earth approximation), the maintained library the C++ nodes' MRPT conversions are checked
against (tests/fixtures/wgs84_enu.yaml, made by scripts/make_geodesy_fixture.py).

The GPS fix arrives as latitude/longitude/altitude around the world's datum; the `map`
frame is ENU with its origin at that datum (REP-105), so x = east, y = north in metres.
"""

import pyproj

# The ellipsoid's constants, for tests and closed-form checks (PROJ has its own).
WGS84_A = 6378137.0                      # semi-major axis, m
WGS84_F = 1.0 / 298.257223563            # flattening
WGS84_B = WGS84_A * (1.0 - WGS84_F)      # semi-minor axis, m
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)     # first eccentricity squared

# Latitude, longitude in degrees (in that order) and ellipsoidal height in, ECEF metres out.
_TO_ECEF = ('+proj=pipeline +step +proj=axisswap +order=2,1 '
            '+step +proj=unitconvert +xy_in=deg +xy_out=rad +step +proj=cart +ellps=WGS84')
_ECEF = pyproj.Transformer.from_pipeline(_TO_ECEF)


def geodetic_to_ecef(latitude_deg, longitude_deg, altitude_m):
    """ECEF (x, y, z) in metres of a WGS84 point given in degrees and ellipsoidal metres."""
    return _ECEF.transform(latitude_deg, longitude_deg, altitude_m, errcheck=True)


def ecef_to_geodetic(x, y, z):
    """Inverse of geodetic_to_ecef: (latitude_deg, longitude_deg, altitude_m)."""
    return _ECEF.transform(x, y, z, direction='INVERSE', errcheck=True)


class EnuFrame:
    """Local east-north-up frame tangent to the ellipsoid at a datum (PROJ's topocentric)."""

    def __init__(self, latitude_deg, longitude_deg, altitude_m=0.0):
        self.datum = (float(latitude_deg), float(longitude_deg), float(altitude_m))
        self._enu = pyproj.Transformer.from_pipeline(
            _TO_ECEF + ' +step +proj=topocentric +ellps=WGS84 +lat_0=%.17g +lon_0=%.17g '
            '+h_0=%.17g' % self.datum)

    @classmethod
    def from_config(cls, config):
        """The frame of features.gps_datum; it must equal the world file's datum."""
        datum = config['features']['gps_datum']
        return cls(datum['latitude'], datum['longitude'], datum['altitude'])

    def from_geodetic(self, latitude_deg, longitude_deg, altitude_m=0.0):
        """(east, north, up) in metres of a WGS84 point."""
        east, north, up = self._enu.transform(latitude_deg, longitude_deg, altitude_m,
                                              errcheck=True)
        return float(east), float(north), float(up)

    def to_geodetic(self, east, north, up=0.0):
        """(latitude_deg, longitude_deg, altitude_m) of a local ENU point."""
        lat, lon, alt = self._enu.transform(east, north, up, direction='INVERSE', errcheck=True)
        return float(lat), float(lon), float(alt)
