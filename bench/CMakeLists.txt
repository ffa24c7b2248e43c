# Benchmark and study programs (timings are printed, never asserted; scripts/bench_*.sh run them).
#   ehl_bench        steady EHL solver: time, cycles and work units per grid    (bench/ehl_tables)
#   bench_transient  bearing Newmark transient: steps per second, energy check  (bench/bearing_sim)
#   ring_study       outer ring: thin-ring check, mesh convergence, CMS vs full  (bench/bearing_sim)
add_executable(ehl_bench ehl_tables/bench_steady.cpp)
target_link_libraries(ehl_bench PRIVATE ehl ehl_heap_policy ehlb::options)

add_executable(bench_transient bearing_sim/bench_transient.cpp)
target_link_libraries(bench_transient PRIVATE bearing ehlb::options)
target_compile_definitions(bench_transient PRIVATE EHLB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(ring_study bearing_sim/ring_study.cpp)
target_link_libraries(ring_study PRIVATE bearing ehlb::options)
