# The master's system tests: SSP reading and its refusals, stepping order
# and algebraic loops, Gauss-Seidel vs Jacobi against analytic answers, --set and refinement on
# systems, the capture system from build/capture.ssp against the in-process library loop, and
# its units exported in the FMI Cross-Check layout, each re-simulated alone (export-cross-check).
# The test FMUs come from tests/master/test_fmus (packaged there); the capture tests skip until
# build/capture.ssp exists (target capture_ssp, part of `all`).
set(master_tests_dir ${CMAKE_CURRENT_SOURCE_DIR}/../master)

dualcap_add_test(system_tests
  SOURCES
    ${master_tests_dir}/support/scratch_dir.cpp
    ${master_tests_dir}/support/run_process.cpp
    ${master_tests_dir}/support/zip_builder.cpp
    support/system_files.cpp
    support/allocation_counter.cpp
    test_dependency_graph.cpp
    test_ssd_parser.cpp
    test_system_load.cpp
    test_stepping_order.cpp
    test_system_simulation.cpp
    test_system_cli.cpp
    test_capture_system.cpp
    test_cross_check_export.cpp
  LIBS dualcap::master dualcap::direct libzip::zip)
target_include_directories(system_tests PRIVATE ${master_tests_dir} ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(system_tests dualcap test_fmu_dahlquist_package test_fmu_feedthrough_package
  test_fmu_coupled_dahlquist_package)
target_compile_definitions(system_tests PRIVATE
  DUALCAP_EXE="$<TARGET_FILE:dualcap>"
  TEST_FMU_DIR="${CMAKE_BINARY_DIR}/tests/master/fmus"
  TEST_FMU_SOURCE_DIR="${master_tests_dir}/test_fmus"
  TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch"
  CAPTURE_SSP="${CMAKE_BINARY_DIR}/capture.ssp"
  CAPTURE_SOURCE_DIR="${PROJECT_SOURCE_DIR}/master/capture/system")

# The capture system's description and parameter sets are valid SSP 1.0.
set(capture ${PROJECT_SOURCE_DIR}/master/capture/system)
dualcap_add_schema_test(system.capture_ssd_validates_against_ssp1_schema
  SCHEMA ssp1/SystemStructureDescription.xsd LABELS system_tests
  FILES ${capture}/SystemStructure.ssd)
dualcap_add_schema_test(system.capture_ssv_validate_against_ssp1_schema
  SCHEMA ssp1/SystemStructureParameterValues.xsd LABELS system_tests
  FILES ${capture}/resources/case1.ssv ${capture}/resources/case2.ssv ${capture}/resources/case3.ssv)
