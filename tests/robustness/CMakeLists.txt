# Reliability and security: misuse of our FMUs by random FMI call sequences,
# numerical faults inside fmi2DoStep, and bad command-line values and files refused by
# `dualcap` without leaving temporary files behind. The fuzz regression inputs live in
# tests/fuzz/ and run here through the same parsers (test_fuzz_regressions.cpp).
get_target_property(_plant_fmu DualArmPlant_fmu DUALCAP_FMU_FILE)
get_target_property(_contact_fmu ImpactContact_fmu DUALCAP_FMU_FILE)
get_target_property(_controller_fmu CaptureController_fmu DUALCAP_FMU_FILE)

dualcap_add_test(robustness_fmu_misuse
  SOURCES call_sequence_model.cpp test_random_fmi_calls.cpp test_numerical_faults.cpp
  LIBS dualcap_test_importer)
target_compile_definitions(robustness_fmu_misuse PRIVATE
  DUALCAP_PLANT_FMU="${_plant_fmu}"
  DUALCAP_CONTACT_FMU="${_contact_fmu}"
  DUALCAP_CONTROLLER_FMU="${_controller_fmu}")
add_dependencies(robustness_fmu_misuse DualArmPlant_fmu ImpactContact_fmu CaptureController_fmu)

# The fuzz corpus and past findings, replayed through the harnesses (tests/fuzz).
dualcap_add_test(robustness_fuzz_regressions
  SOURCES test_fuzz_regressions.cpp
  LIBS dualcap_fuzz_harnesses)
target_compile_definitions(robustness_fuzz_regressions PRIVATE
  DUALCAP_FUZZ_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")

# `dualcap` refusing bad values and input tables; numerical faults reported by the master.
set(_master_tests ${PROJECT_SOURCE_DIR}/tests/master)
dualcap_add_test(robustness_cli
  SOURCES ${_master_tests}/support/scratch_dir.cpp ${_master_tests}/support/run_process.cpp
          test_cli_refusals.cpp
  LIBS dualcap::master)
target_include_directories(robustness_cli PRIVATE ${_master_tests})
add_dependencies(robustness_cli dualcap DualArmPlant_fmu test_fmu_dahlquist_package test_fmu_feedthrough_package)
target_compile_definitions(robustness_cli PRIVATE
  DUALCAP_EXE="$<TARGET_FILE:dualcap>"
  DUALCAP_PLANT_FMU="${_plant_fmu}"
  TEST_FMU_DIR="${CMAKE_BINARY_DIR}/tests/master/fmus"
  TEST_FMU_SOURCE_DIR="${_master_tests}/test_fmus"
  TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")

# `dualcap sweep --isolate` (each run in a child process) against a capture system whose contact
# unit really crashes (crashing_contact/: test only), SIGINT/SIGTERM of `dualcap sweep`
# leaving no temporary directory and no child process behind, and the report of an FMU that
# exits or crashes inside fmi2DoStep (test_dying_fmu.cpp).
add_library(dualcap_test_crashing_contact STATIC crashing_contact/crashing_contact.cpp)
target_link_libraries(dualcap_test_crashing_contact PUBLIC dualcap_fmu_impact_contact)
dualcap_add_fmu(CrashingContact
  SOURCES crashing_contact/unit.cpp
  LIBS dualcap_test_crashing_contact
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
get_target_property(_crashing_fmu CrashingContact_fmu DUALCAP_FMU_FILE)
set(_crash_system ${CMAKE_CURRENT_BINARY_DIR}/crash_system)
add_custom_command(OUTPUT ${_crash_system}/SystemStructure.ssd
  COMMAND ${CMAKE_COMMAND} -DCAPTURE=${CMAKE_BINARY_DIR}/capture -DFMU=${_crashing_fmu} -DOUT=${_crash_system}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/crashing_contact/stage_system.cmake
  DEPENDS capture_ssp CrashingContact_fmu ${_crashing_fmu} ${CMAKE_BINARY_DIR}/capture.ssp
          ${CMAKE_CURRENT_SOURCE_DIR}/crashing_contact/stage_system.cmake
  COMMENT "Staging the capture system with CrashingContact"
  VERBATIM)
add_custom_target(crash_system DEPENDS ${_crash_system}/SystemStructure.ssd)

dualcap_add_test(robustness_sweep_isolation
  SOURCES ${_master_tests}/support/scratch_dir.cpp ${_master_tests}/support/run_process.cpp
          ${PROJECT_SOURCE_DIR}/tests/sweep/support.cpp test_sweep_isolation.cpp test_sweep_interrupt.cpp
          test_dying_fmu.cpp
  LIBS dualcap::sweep)
target_include_directories(robustness_sweep_isolation PRIVATE ${_master_tests} ${PROJECT_SOURCE_DIR}/tests/sweep)
add_dependencies(robustness_sweep_isolation dualcap crash_system)
target_compile_definitions(robustness_sweep_isolation PRIVATE
  DUALCAP_EXE="$<TARGET_FILE:dualcap>"
  DUALCAP_CRASH_SYSTEM="${_crash_system}/SystemStructure.ssd"
  TEST_FMU_DIR="${CMAKE_BINARY_DIR}/tests/master/fmus"
  TEST_FMU_SOURCE_DIR="${_master_tests}/test_fmus"
  TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")

# Reliability at the edges of a run (edges/): a refused run of any command leaves the
# files in its output paths byte for byte; SIGHUP, SIGPIPE and a closed reader leave no
# temporary folder and no half row; steps that do not fit the run, undriven inputs, non-finite
# results and the messages that misled; the figure scripts ended with the command that a signal
# ends, a closed reader that gives no traceback, and reproduce stopping in order.
dualcap_add_test(robustness_edges
  SOURCES ${_master_tests}/support/scratch_dir.cpp edges/edge_support.cpp edges/test_output_preservation.cpp
          edges/test_signals.cpp edges/test_run_checks.cpp edges/test_option_checks.cpp edges/test_figure_children.cpp
  LIBS dualcap::master)
target_include_directories(robustness_edges PRIVATE ${_master_tests})
add_dependencies(robustness_edges dualcap capture_ssp DualArmPlant_fmu test_fmu_dahlquist_package test_fmu_feedthrough_package)
target_compile_definitions(robustness_edges PRIVATE
  DUALCAP_EXE="$<TARGET_FILE:dualcap>"
  DUALCAP_PLANT_FMU="${_plant_fmu}"
  DUALCAP_CAPTURE_SSP="${CMAKE_BINARY_DIR}/capture.ssp"
  DUALCAP_CAPTURE_DIR="${CMAKE_BINARY_DIR}/capture"
  DUALCAP_DAHLQUIST_FMU="${CMAKE_BINARY_DIR}/tests/master/fmus/dahlquist.fmu"
  DUALCAP_FEEDTHROUGH_FMU="${CMAKE_BINARY_DIR}/tests/master/fmus/feedthrough.fmu"
  TEST_FMU_DIR="${CMAKE_BINARY_DIR}/tests/master/fmus"
  TEST_FMU_SOURCE_DIR="${_master_tests}/test_fmus"
  TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
