# Build options and the warning/sanitizer flags shared by every target of the project.
option(EHLB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(EHLB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EHLB_WERROR "Treat warnings as errors" OFF)
option(EHLB_FUZZ "Build the libFuzzer harnesses (clang only; see scripts/fuzz.sh)" OFF)

add_library(project_options INTERFACE)
add_library(ehlb::options ALIAS project_options)
target_compile_features(project_options INTERFACE cxx_std_20)
target_compile_options(project_options INTERFACE -Wall -Wextra -Wpedantic)
if(EHLB_WERROR)
  target_compile_options(project_options INTERFACE -Werror)
endif()
if(EHLB_SANITIZE)
  target_compile_options(project_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(project_options INTERFACE -fsanitize=address,undefined)
endif()
