# bearing: outer-ring FE, CMS, balls, contact geometry, statics, modes, Newmark, FRF;
# bearing_sim: the command-line tool on top.
add_library(bearing
  # configuration, kinematics, rigid-ring statics, contact analysis, command line
  bearing_config.cpp
  kinematics.cpp
  rigid_ring.cpp
  contact_analysis.cpp
  app.cpp
  # bearing model: ring interface, contact laws, balls and contact geometry, statics, modes, mode tracking
  outer_ring.cpp
  contact_laws.cpp
  bearing_model.cpp
  statics.cpp
  modal.cpp
  mode_tracking.cpp
  analysis.cpp
  results_io.cpp
  # outer ring: section geometry, mapped Q9 mesh, Fourier-axisymmetric FE, eigen-solver, CMS reduction
  ring_section.cpp
  ring_mesh.cpp
  subspace_eigen.cpp
  ring_fe.cpp
  cms.cpp
  # transient dynamics (issue 7): tabulated contact laws, Newmark + modified Newton-Raphson, random
  # excitation, Welch FRFs, modal damping, the transient analysis and command
  contact_interpolant.cpp
  block_diagonal.cpp
  dense_matvec.cpp
  newmark.cpp
  excitation.cpp
  frf.cpp
  modal_damping.cpp
  transient_analysis.cpp
  transient_app.cpp)
target_include_directories(bearing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bearing
  PUBLIC common Eigen3::Eigen ehlb::options
  PRIVATE ehlb_hdf5 CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::FFTW3)

add_executable(bearing_sim main.cpp)
target_link_libraries(bearing_sim PRIVATE bearing ehlb::options)
