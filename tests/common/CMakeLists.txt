ehlb_add_test(test_common
  SOURCES
    test_elliptic.cpp
  LIBS common
  LABELS unit)
