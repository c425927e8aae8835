include(GoogleTest)

# Compile options of the test executables' own sources only, after the tree's; the libraries
# under test keep the tree's. The ASan+UBSan tree leaves UBSan out of them (.ci/sanitizer-builds).
set(DUALCAP_TEST_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the test executables' sources (;-list)")

# dualcap_add_test(NAME SOURCES a.cpp b.cpp LIBS x y): one GoogleTest executable, its cases
# registered with CTest one by one.
# COST: CTest starts the costlier tests first under -j (a fresh tree has no timings of its own);
# the executables' end-to-end tests, which take tens of seconds, would otherwise come last and
# run alone on one core.
function(dualcap_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${DUALCAP_TEST_COMPILE_OPTIONS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  set(properties LABELS "${name}")
  if(ARG_COST)
    list(APPEND properties COST ${ARG_COST})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# The FMI 2.0 / SSP 1.0 XML schemas are not part of the repository. A folder holding fmi2/ and
# ssp1/ is named by this cache variable or, at test time, by the environment variable of the same
# name (which wins); with neither, the schema tests are reported as skipped, never failed.

set(DUALCAP_SCHEMA_DIR "" CACHE PATH "FMI 2.0 / SSP 1.0 XML schemas (folder with fmi2/, ssp1/); empty: skip the schema tests")
# dualcap_add_schema_test(NAME SCHEMA rel/path.xsd FILES a.xml... LABELS l): xmllint against
# a schema under the schema folder, skipped (exit 77) when no folder is given.
function(dualcap_add_schema_test name)
  cmake_parse_arguments(ARG "" "SCHEMA" "FILES;LABELS" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/support/validate_xml.sh "${DUALCAP_SCHEMA_DIR}" ${ARG_SCHEMA} ${ARG_FILES})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "${ARG_LABELS}")
endfunction()

# The micro-benchmarks (bench_*, not CTest tests) of every suite: built where Google Benchmark is
# found, unless DUALCAP_BENCHMARKS is off (the sanitizer trees, which never run them).
if(DUALCAP_BENCHMARKS)
  find_package(benchmark QUIET CONFIG)
endif()

foreach(suite plant contact controller scenario fmus master system fuzz robustness sweep reproduction bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
