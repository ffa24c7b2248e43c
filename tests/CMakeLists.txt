add_subdirectory(common)
add_subdirectory(ehl_tables)
add_subdirectory(bearing_sim)
add_subdirectory(scripts)
add_subdirectory(regression)

# Malformed inputs across both tools: each must fail cleanly.
ehlb_add_script_test(BadInputs.Corpus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_bad_inputs.sh $<TARGET_FILE:bearing_sim> $<TARGET_FILE:ehl_tables>
          ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs
  LABELS unit
  TIMEOUT 300)

if(EHLB_FUZZ)
  add_subdirectory(fuzz)
endif()
