# Kernel micro-benchmarks (Google Benchmark, libbenchmark-dev): built when the package is there, never run by
# ctest (they print timings, docs/performance.md).
find_package(benchmark CONFIG QUIET)
if(benchmark_FOUND)
  add_executable(pair_pass_bench pair_pass_bench.cpp)
  target_link_libraries(pair_pass_bench PRIVATE cellsim_engine benchmark::benchmark)
endif()
