# bearing_sim: the online stage.
#   config/     the bearing configuration (schema, validation, effective config)
#   ring/       outer ring: section, Q9 mesh, Fourier-axisymmetric FE, eigen-solver, CMS reduction
#   contact/    contact kinematics, building a contact law from the config, tabulated laws for the
#               time integration, rigid-ring (Harris) statics
#   model/      the bearing model (balls + ring), statics, modes, mode tracking
#   analysis/   the analyses behind the commands (statics, modes, speed sweep, contact report)
#   transient/  Newmark + modified Newton-Raphson, random excitation, Welch FRFs, modal damping
#   io/         CSV and HDF5 result files
#   app/        the bearing_sim command line
add_library(bearing
  config/bearing_config.cpp
  ring/ring_section.cpp
  ring/ring_mesh.cpp
  ring/subspace_eigen.cpp
  ring/ring_fe.cpp
  ring/cms.cpp
  ring/outer_ring.cpp
  contact/kinematics.cpp
  contact/contact_law_builder.cpp
  contact/contact_interpolant.cpp
  contact/rigid_ring_statics.cpp
  model/block_diagonal.cpp
  model/bearing_model.cpp
  model/statics.cpp
  model/modal.cpp
  model/mode_tracking.cpp
  analysis/bearing_analysis.cpp
  analysis/contact_analysis.cpp
  transient/dense_matvec.cpp
  transient/newmark.cpp
  transient/excitation.cpp
  transient/frf.cpp
  transient/modal_damping.cpp
  transient/transient_analysis.cpp
  io/output_fields.cpp
  io/results_io.cpp)
target_include_directories(bearing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bearing
  PUBLIC common Eigen3::Eigen ehlb::options
  PRIVATE ehlb_hdf5 nlohmann_json::nlohmann_json PkgConfig::FFTW3)

# bearing_sim: run | static | modes | sweep | transient | contact | keys | fields
add_executable(bearing_sim
  app/main.cpp
  app/app_common.cpp
  app/bearing_sim_app.cpp
  app/bearing_contact_app.cpp
  app/bearing_transient_app.cpp)
target_link_libraries(bearing_sim PRIVATE bearing ehlb_hdf5 CLI11::CLI11 nlohmann_json::nlohmann_json
  PkgConfig::FFTW3 ehlb::options)
