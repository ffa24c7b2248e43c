# ehlb_add_test(<name> SOURCES <files...> LIBS <targets...> LABELS <unit|mpi|regression...>
#               [TIMEOUT <s>])
# Builds one GoogleTest executable and registers each of its tests with CTest under the labels.
include(GoogleTest)
function(ehlb_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    message(FATAL_ERROR "ehlb_add_test(${name}): LABELS is required")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main ehlb::options)
  target_compile_definitions(${name} PRIVATE
    EHLB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" EHLB_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

# ehlb_add_script_test(<name> COMMAND <cmd...> LABELS <labels...> [TIMEOUT <s>] [SERIAL])
# Registers a script or program run as one CTest test (integration tests of the executables).
function(ehlb_add_script_test name)
  cmake_parse_arguments(ARG "SERIAL" "TIMEOUT" "COMMAND;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    message(FATAL_ERROR "ehlb_add_script_test(${name}): LABELS is required")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${ARG_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  if(ARG_SERIAL)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()
