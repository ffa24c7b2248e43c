ehlb_add_test(test_common
  SOURCES
    physics/test_elliptic.cpp
    physics/test_hertz.cpp
    physics/test_moes.cpp
    physics/test_lubricant.cpp
    physics/test_ehl_fits.cpp
    physics/test_contact_law.cpp
    io/test_config.cpp
    io/test_hdf5.cpp
    table/test_ehl_table.cpp
    io/test_output.cpp
  LIBS common
  LABELS unit)
