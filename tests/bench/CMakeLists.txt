# Micro-benchmarks of the master (Google Benchmark; not CTest tests): docs/PERFORMANCE.md.
# The per-library ones live beside their tests (tests/plant, tests/contact, tests/controller).
if(benchmark_FOUND)
  add_executable(bench_master bench_master.cpp)
  target_link_libraries(bench_master PRIVATE dualcap::master benchmark::benchmark)
  # The trivial FMUs of the master's tests: their cost is the master's, not a model's.
  add_dependencies(bench_master test_fmu_dahlquist_package test_fmu_feedthrough_package)
  target_compile_definitions(bench_master PRIVATE
    DUALCAP_TEST_FMU_DIR="${CMAKE_BINARY_DIR}/tests/master/fmus")
endif()
