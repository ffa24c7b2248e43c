# Program version and git commit, regenerated at every build (only rewritten when they change) so that
# every output can record the exact commit it was made with.
set(EHLB_VERSION_CPP "${CMAKE_BINARY_DIR}/generated/version_info.cpp")
add_custom_target(ehlb_version_info
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${EHLB_VERSION_CPP}
    -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${EHLB_VERSION_CPP}
  COMMENT "Recording git commit"
  VERBATIM)
