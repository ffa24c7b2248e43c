# Tests of the bearing library and the bearing_sim tool.
ehlb_add_test(test_bearing_config
  SOURCES
    test_bearing_config.cpp
    test_rigid_ring.cpp
    test_bearing_model.cpp
    test_mode_tracking.cpp
  LIBS bearing
  LABELS unit)

# Outer ring: section, mesher, Fourier-axisymmetric FE, CMS reduction (coarse/default meshes, ~seconds).
ehlb_add_test(test_ring
  SOURCES
    test_ring_fe.cpp
    test_cms.cpp
  LIBS bearing
  LABELS unit)

# Outer-ring study (not a test): thin-ring check, 6202 mesh convergence, CMS vs full, static load,
# build and raceway-map timings. Run: build/<dir>/tests/bearing/ring_study
add_executable(ring_study ring_study.cpp)
target_link_libraries(ring_study PRIVATE bearing ehlb::options)

# Transient dynamics (issue 7): benchmark and study program (not a test; timings are not asserted).
# Run: build/<dir>/tests/bearing/bench_transient steps|run|energy [config] [--set k=v ...]
add_executable(bench_transient bench_transient.cpp)
target_link_libraries(bench_transient PRIVATE bearing ehlb::options)
target_compile_definitions(bench_transient PRIVATE EHLB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Transient dynamics (issue 7): Newmark + modified Newton-Raphson, excitation, Welch FRFs, modal damping,
# the bearing transient (fast residual path, small-amplitude frequencies, damping pipeline).
ehlb_add_test(test_transient
  SOURCES
    test_newmark.cpp
    test_linear_kernels.cpp
    test_frf.cpp
    test_transient.cpp
  LIBS bearing
  LABELS unit)
