# Fuzzing. The harnesses (harnesses.cpp) build in every configuration, because
# tests/robustness replays the seed corpus and the regression inputs through them; the libFuzzer
# executables fuzz_<harness> only with clang and DUALCAP_FUZZ=ON (the ASan+UBSan tree of
# .ci/sanitizer-builds, which .ci/fuzz runs them from).
add_library(dualcap_fuzz_harnesses STATIC harnesses.cpp)
target_include_directories(dualcap_fuzz_harnesses PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dualcap_fuzz_harnesses PUBLIC dualcap::master)
target_compile_definitions(dualcap_fuzz_harnesses PRIVATE
  DUALCAP_FUZZ_FEEDTHROUGH_XML="${PROJECT_SOURCE_DIR}/tests/master/test_fmus/feedthrough.xml"
  DUALCAP_FUZZ_SSD_BASE="${CMAKE_CURRENT_SOURCE_DIR}/ssd_base")

option(DUALCAP_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
if(DUALCAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DUALCAP_FUZZ needs clang++ (Debian: clang libclang-rt-14-dev)")
  endif()
  # libFuzzer's coverage feedback: the parsers (the master library) and the harnesses. The rest
  # of the build, and so the test suite that shares the tree, stays without it.
  foreach(fuzzed dualcap_master dualcap_fuzz_harnesses)
    target_compile_options(${fuzzed} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  foreach(harness model_description input_csv start_value system_structure parameter_set)
    add_executable(fuzz_${harness} fuzz_${harness}.cpp)
    target_link_libraries(fuzz_${harness} PRIVATE dualcap_fuzz_harnesses)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
