# Tests of the bearing library and the bearing_sim tool.
ehlb_add_test(test_bearing_config
  SOURCES
    test_bearing_config.cpp
    test_rigid_ring.cpp
  LIBS bearing
  LABELS unit)
