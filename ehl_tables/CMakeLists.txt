# ehl_tables: the offline stage.
#   multigrid/  grids, grid transfers, line relaxation, elastic deformation (exact cell integrals of the
#               kernel, zero-padded FFT convolution with FFTW), the FAS cycle
#   steady/     discretization of the steady EHL equations, lubricant coefficient kernel, steady solver
#   transient/  transient EHL with the ball's equation of motion, damping fit and its error estimate
#   impedance/  dynamic stiffness and damping k(w), C(w) by forced oscillation and by the linearised
#               problem in the frequency domain
#   sweep/      table sweep: config, case runner, journal (MPI-free) and the MPI scheduler (ehl_sweep)
#   app/        the ehl_tables command line
add_library(ehl
  multigrid/grid.cpp
  multigrid/deformation.cpp
  multigrid/grid_transfer.cpp
  multigrid/relaxation.cpp
  multigrid/fas_cycle.cpp
  steady/discretization.cpp
  steady/coefficient_kernel.cpp
  steady/steady_solver.cpp
  transient/transient_solver.cpp
  transient/damping_fit.cpp
  impedance/contact_impedance.cpp
  impedance/linear_impedance.cpp
  sweep/sweep_config.cpp
  sweep/sweep_runner.cpp
  sweep/sweep_journal.cpp)
# exp/log of the lubricant laws vectorised through the SIMD math library (finite inputs by contract)
set_source_files_properties(steady/coefficient_kernel.cpp PROPERTIES COMPILE_OPTIONS "-ffast-math;-fopenmp-simd")
target_include_directories(ehl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ehl PUBLIC common Eigen3::Eigen PkgConfig::FFTW3 ehlb::options
  PRIVATE nlohmann_json::nlohmann_json)

# The only library that links MPI: the sweep's scheduler and its MPI environment.
add_library(ehl_sweep sweep/sweep_mpi.cpp)
target_link_libraries(ehl_sweep PUBLIC ehl MPI::MPI_CXX ehlb::options)

# The process-wide heap policy of the EHL programs (the tool and the benchmark).
add_library(ehl_heap_policy STATIC app/heap_policy.cpp)
target_include_directories(ehl_heap_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ehl_heap_policy PRIVATE ehlb::options)

# ehl_tables: solve | transient | impedance | sweep | info | lookup | fit
add_executable(ehl_tables
  app/main.cpp
  app/solve_app.cpp
  app/table_app.cpp
  app/ehl_transient_app.cpp
  app/impedance_app.cpp
  app/contact_cli_options.cpp
  app/json_attributes.cpp)
target_link_libraries(ehl_tables PRIVATE ehl ehl_sweep ehl_heap_policy common CLI11::CLI11
  nlohmann_json::nlohmann_json ehlb::options)
