# libFuzzer harnesses (clang only; configured by scripts/fuzz.sh with -DEHLB_FUZZ=ON).
foreach(h fuzz_config fuzz_table)
  add_executable(${h} ${h}.cpp)
  target_link_libraries(${h} PRIVATE bearing ehl common ehlb::options)
  target_compile_options(${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
endforeach()
