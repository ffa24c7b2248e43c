ehlb_add_test(test_common
  SOURCES
    test_elliptic.cpp
    test_hertz.cpp
    test_moes.cpp
    test_lubricant.cpp
    test_ehl_fits.cpp
    test_contact_law.cpp
    test_config.cpp
    test_hdf5.cpp
    test_ehl_table.cpp
    test_output.cpp
  LIBS common
  LABELS unit)
