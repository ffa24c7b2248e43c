# ehl: steady (and later transient) EHL point-contact solver, MPI-free; ehl_bench: benchmark program.
add_library(ehl
  grid.cpp
  deformation.cpp
  discretization.cpp
  relaxation.cpp
  multigrid.cpp
  coefficient_kernel.cpp
  fas_cycle.cpp
  steady_solver.cpp
  transient_solver.cpp
  damping_fit.cpp
  contact_impedance.cpp
  heap_policy.cpp)
# exp/log of the lubricant laws vectorised through the SIMD math library (finite inputs by contract)
set_source_files_properties(coefficient_kernel.cpp PROPERTIES COMPILE_OPTIONS "-ffast-math;-fopenmp-simd")
target_include_directories(ehl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ehl PUBLIC common Eigen3::Eigen PkgConfig::FFTW3 ehlb::options)

add_executable(ehl_bench bench_steady.cpp)
target_link_libraries(ehl_bench PRIVATE ehl ehlb::options)

# Table sweep: config, case runner and journal are MPI-free (part of ehl); ehl_sweep is the only library
# that links MPI (scheduler, RAII session).
target_sources(ehl PRIVATE sweep_config.cpp sweep_runner.cpp sweep_journal.cpp)
target_link_libraries(ehl PRIVATE nlohmann_json::nlohmann_json)
add_library(ehl_sweep sweep_mpi.cpp)
target_link_libraries(ehl_sweep PUBLIC ehl MPI::MPI_CXX ehlb::options)

# ehl_tables: command line (`ehl_tables solve | sweep | info | fit`).
add_executable(ehl_tables main.cpp solve_app.cpp table_app.cpp transient_app.cpp impedance_app.cpp contact_cli_options.cpp
  json_attributes.cpp)
target_link_libraries(ehl_tables PRIVATE ehl ehl_sweep common CLI11::CLI11 nlohmann_json::nlohmann_json ehlb::options)
