# common: what both stages share.
#   core/     the project error type, CPU dispatch of hot kernels, the build's version
#   physics/  elliptic integrals, Hertz, Moes groups, lubricant laws, the paper's corrected fits,
#             published film formulas, the dry and fitted EHL contact laws
#   table/    the EHL table: schema, reader/writer, seal, interpolation, the table contact law
#   io/       strict TOML configuration, the HDF5 RAII wrapper, atomic result files
add_library(common
  core/error.cpp
  physics/elliptic.cpp
  physics/hertz.cpp
  physics/moes.cpp
  physics/lubricant.cpp
  physics/ehl_fits.cpp
  physics/film_formulas.cpp
  physics/contact_law.cpp
  io/config.cpp
  io/hdf5_file.cpp
  io/output.cpp
  table/interpolation.cpp
  table/ehl_table.cpp
  table/table_seal.cpp
  table/table_impedance.cpp
  table/table_interpolator.cpp
  table/table_contact_law.cpp
  ${EHLB_VERSION_CPP})
set_source_files_properties(${EHLB_VERSION_CPP} PROPERTIES GENERATED TRUE)
add_dependencies(common ehlb_version_info)
target_include_directories(common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common
  PUBLIC Eigen3::Eigen ehlb::options
  PRIVATE ehlb_hdf5 tomlplusplus::tomlplusplus)
