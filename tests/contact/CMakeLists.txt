dualcap_add_test(contact_tests
  SOURCES
    test_contact_parameters.cpp
    test_parameter_fields.cpp
    test_tip_contact.cpp
    test_impact.cpp
    test_base_proximity.cpp
    test_no_allocation.cpp
  LIBS dualcap::contact)
# test_no_allocation.cpp replaces the global operator new: in a unity build it is compiled on its own (GCC
# would see the counting new and the library's delete in one file and warn of a mismatch).
set_source_files_properties(test_no_allocation.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Timing of the per-step contact evaluation; run by hand, not a CTest test.
if(benchmark_FOUND)
  add_executable(bench_contact bench_contact.cpp)
  target_link_libraries(bench_contact PRIVATE dualcap::contact benchmark::benchmark benchmark::benchmark_main)
else()
  message(STATUS "dualcap: Google Benchmark not found (Debian package libbenchmark-dev): bench_contact skipped")
endif()
