# Tests of the ehl library and the ehl_tables tool.
ehlb_add_test(test_ehl
  SOURCES
    multigrid/test_ehl_deformation.cpp
    steady/test_ehl_discretization.cpp
    steady/test_ehl_steady.cpp
    multigrid/test_ehl_fas.cpp
  LIBS ehl
  LABELS unit)

# Table sweep: config, journal, case runner (unit); MPI scheduling with kill and resume (mpi).
ehlb_add_test(test_sweep
  SOURCES sweep/test_sweep.cpp
  LIBS ehl
  LABELS unit)
ehlb_add_script_test(Sweep.MpiKillAndResume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_mpi_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi
  LABELS mpi
  TIMEOUT 600
  SERIAL)

# Transient EHL with the equation of motion, damping fit and its error estimate: coarse grids.
ehlb_add_test(test_ehl_transient
  SOURCES transient/test_ehl_transient.cpp
  LIBS ehl
  LABELS unit)
# Forced oscillation: dynamic stiffness and damping of the contact (65^2).
ehlb_add_test(test_contact_impedance
  SOURCES impedance/test_contact_impedance.cpp
  LIBS ehl
  LABELS unit)
ehlb_add_test(test_sweep_damping
  SOURCES sweep/test_sweep_damping.cpp
  LIBS ehl
  LABELS unit)
ehlb_add_test(test_sweep_impedance
  SOURCES sweep/test_sweep_impedance.cpp
  LIBS ehl
  LABELS unit)
ehlb_add_script_test(Sweep.DampingKillAndResume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_damping_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/sweep_damping
  LABELS mpi
  TIMEOUT 600
  SERIAL)
# Impedance section: --impedance-from with --retry-failed (impedance | stiffness | all) on an edited tiny table
# (33^2, 2 ranks), `info` and `lookup --w` on the shipped table against h5py, their errors (about 15 s).
ehlb_add_script_test(Sweep.ImpedanceRetryInfoLookup
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_impedance_cli_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/sweep_impedance_cli
  LABELS mpi
  TIMEOUT 300
  SERIAL)

# `ehl_tables solve` outputs: JSON keys, HDF5 fields/axes/input attributes, --config = flags (33^2, < 10 s).
ehlb_add_script_test(Solve.OutputsJsonHdf5Config
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/solve_outputs_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/solve_outputs
  LABELS unit
  TIMEOUT 60)
# The linearised problem in the frequency domain: kernel, w = 0 limit, against the forced oscillation (33^2).
ehlb_add_test(test_linear_impedance
  SOURCES impedance/test_linear_impedance.cpp
  LIBS ehl
  LABELS unit)
# `ehl_tables impedance --method linear|time`: same JSON plus "method", linear against time at w = 1, errors
# (33^2, a few seconds).
ehlb_add_script_test(Impedance.MethodLinearOrTime
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/impedance_method_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/impedance_method
  LABELS unit
  TIMEOUT 120)
