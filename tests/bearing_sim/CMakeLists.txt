# Tests of the bearing library and the bearing_sim tool.
ehlb_add_test(test_bearing_config
  SOURCES
    config/test_bearing_config.cpp
    contact/test_rigid_ring_statics.cpp
    model/test_bearing_model.cpp
    model/test_mode_tracking.cpp
  LIBS bearing
  LABELS unit)

# Outer ring: section, mesher, Fourier-axisymmetric FE, CMS reduction (coarse/default meshes, ~seconds).
ehlb_add_test(test_ring
  SOURCES
    ring/test_ring_fe.cpp
    ring/test_cms.cpp
  LIBS bearing
  LABELS unit)

# Transient dynamics: Newmark + modified Newton-Raphson, excitation, Welch FRFs, modal damping,
# the bearing transient (fast residual path, small-amplitude frequencies, damping pipeline).
ehlb_add_test(test_transient
  SOURCES
    transient/test_newmark.cpp
    transient/test_linear_kernels.cpp
    transient/test_frf.cpp
    transient/test_transient.cpp
  LIBS bearing
  LABELS unit)

# The table of output fields: unique names, unit suffixes, the HDF5 naming rule, the `fields` listing.
ehlb_add_test(test_output_fields
  SOURCES
    io/test_output_fields.cpp
  LIBS bearing
  LABELS unit)
add_dependencies(test_output_fields bearing_sim)
