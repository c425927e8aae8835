# Reliability and security (issue 7): misuse of our FMUs by random FMI call sequences,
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
