# common: physics shared by both stages (Hertz, Moes, lubricant laws, paper fits, contact laws),
# errors, configuration, HDF5 access and the table schema.
add_library(common
  error.cpp
  elliptic.cpp
  hertz.cpp
  moes.cpp
  lubricant.cpp
  ehl_fits.cpp
  film_formulas.cpp
  contact_law.cpp
  config.cpp
  hdf5_file.cpp
  output.cpp
  interpolation.cpp
  ehl_table.cpp
  table_seal.cpp
  table_impedance.cpp
  table_interpolator.cpp
  table_contact_law.cpp
  ${EHLB_VERSION_CPP})
set_source_files_properties(${EHLB_VERSION_CPP} PROPERTIES GENERATED TRUE)
add_dependencies(common ehlb_version_info)
target_include_directories(common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common
  PUBLIC Eigen3::Eigen ehlb::options
  PRIVATE ehlb_hdf5 tomlplusplus::tomlplusplus)
