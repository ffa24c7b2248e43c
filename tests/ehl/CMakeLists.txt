# Tests of the ehl library and the ehl_tables tool.
ehlb_add_test(test_ehl
  SOURCES
    test_ehl_deformation.cpp
    test_ehl_discretization.cpp
    test_ehl_steady.cpp
    test_ehl_fas.cpp
  LIBS ehl
  LABELS unit)

# Table sweep: config, journal, case runner (unit); MPI scheduling with kill and resume (mpi).
ehlb_add_test(test_sweep
  SOURCES test_sweep.cpp
  LIBS ehl
  LABELS unit)
ehlb_add_script_test(Sweep.MpiKillAndResume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi
  LABELS mpi
  TIMEOUT 600
  SERIAL)

# Transient EHL with the equation of motion, damping fit and its error estimate (issue 6): coarse grids.
ehlb_add_test(test_ehl_transient
  SOURCES test_ehl_transient.cpp
  LIBS ehl
  LABELS unit)
ehlb_add_test(test_sweep_damping
  SOURCES test_sweep_damping.cpp
  LIBS ehl
  LABELS unit)
ehlb_add_script_test(Sweep.DampingKillAndResume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_damping_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/sweep_damping
  LABELS mpi
  TIMEOUT 600
  SERIAL)
