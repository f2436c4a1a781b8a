# GPS datum: the WGS84 point that is the origin of the map frame (ENU, REP-105).
# One file for every node that converts between GPS and map coordinates (simulator,
# EKF, learner); the launch files load it into each node's private namespace.
datum:
  latitude: 40.4168     # deg
  longitude: -3.7038    # deg
  altitude: 650.0       # m above the WGS84 ellipsoid
