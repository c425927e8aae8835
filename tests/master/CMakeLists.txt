# The master's tests. The FMUs they run are written for the tests, in plain C, in
# test_fmus/, packaged as .fmu here at build time, and never shipped.

set(test_fmu_dir ${CMAKE_CURRENT_BINARY_DIR}/fmus)
set(test_fmu_stage ${CMAKE_CURRENT_BINARY_DIR}/fmu_stage)

# dualcap_test_fmu(NAME [RESOURCES]): test_fmus/NAME.c + the common framework -> binary
# NAME.so; test_fmus/NAME.xml as modelDescription.xml -> ${test_fmu_dir}/NAME.fmu.
function(dualcap_test_fmu name)
  cmake_parse_arguments(ARG "RESOURCES" "" "" ${ARGN})
  set(stage ${test_fmu_stage}/${name})
  add_library(test_fmu_${name} MODULE test_fmus/test_fmu.c test_fmus/${name}.c)
  target_link_libraries(test_fmu_${name} PRIVATE m)
  set_target_properties(test_fmu_${name} PROPERTIES
    PREFIX "" OUTPUT_NAME ${name} C_STANDARD 11 C_STANDARD_REQUIRED ON
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64)
  set(contents modelDescription.xml binaries)
  set(copy_resources "")
  if(ARG_RESOURCES)
    list(APPEND contents resources)
    set(copy_resources COMMAND ${CMAKE_COMMAND} -E copy_directory
        ${CMAKE_CURRENT_SOURCE_DIR}/test_fmus/resources ${stage}/resources)
  endif()
  add_custom_command(
    OUTPUT ${test_fmu_dir}/${name}.fmu
    COMMAND ${CMAKE_COMMAND} -E make_directory ${test_fmu_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/test_fmus/${name}.xml ${stage}/modelDescription.xml
    ${copy_resources}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${test_fmu_dir}/${name}.fmu
    COMMAND ${CMAKE_COMMAND} -E tar cf ${test_fmu_dir}/${name}.fmu --format=zip -- ${contents}
    WORKING_DIRECTORY ${stage}
    DEPENDS test_fmu_${name} test_fmus/${name}.xml
    COMMENT "Packaging test FMU ${name}.fmu"
    VERBATIM)
  add_custom_target(test_fmu_${name}_package DEPENDS ${test_fmu_dir}/${name}.fmu)
endfunction()

dualcap_test_fmu(dahlquist)
dualcap_test_fmu(bouncing_ball)
dualcap_test_fmu(feedthrough RESOURCES)
dualcap_test_fmu(discard)
dualcap_test_fmu(coupled_dahlquist)  # for the system tests (tests/system)

# The Dahlquist binary without fmi2DoStep, for the missing-symbol refusal.
add_library(test_fmu_dahlquist_no_do_step MODULE test_fmus/test_fmu.c test_fmus/dahlquist.c)
target_compile_definitions(test_fmu_dahlquist_no_do_step PRIVATE TEST_FMU_OMIT_DO_STEP)
target_link_libraries(test_fmu_dahlquist_no_do_step PRIVATE m)
set_target_properties(test_fmu_dahlquist_no_do_step PROPERTIES PREFIX "" OUTPUT_NAME dahlquist_no_do_step
  C_STANDARD 11 C_STANDARD_REQUIRED ON)

dualcap_add_test(master_tests
  SOURCES
    support/scratch_dir.cpp
    support/zip_builder.cpp
    support/run_process.cpp
    test_archive.cpp
    test_atomic_file.cpp
    test_cli.cpp
    test_communication_grid.cpp
    test_csv_writer.cpp
    test_mat_file.cpp
    test_fmu_api.cpp
    test_input_table.cpp
    test_load_refusals.cpp
    test_model_description.cpp
    test_start_values.cpp
    test_temp_dir.cpp
  LIBS dualcap::master libzip::zip)
target_include_directories(master_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(master_tests dualcap test_fmu_dahlquist_package test_fmu_bouncing_ball_package
  test_fmu_feedthrough_package test_fmu_discard_package test_fmu_dahlquist_no_do_step)
target_compile_definitions(master_tests PRIVATE
  DUALCAP_EXE="$<TARGET_FILE:dualcap>"
  TEST_FMU_DIR="${test_fmu_dir}"
  TEST_FMU_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test_fmus"
  TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch"
  DAHLQUIST_BINARY="$<TARGET_FILE:test_fmu_dahlquist>"
  DAHLQUIST_NO_DO_STEP_BINARY="$<TARGET_FILE:test_fmu_dahlquist_no_do_step>")

# The results CSV written beside the run (a writer thread): its own executable, so that the
# ThreadSanitizer tree (.ci/sanitizers) builds and runs it without the rest of the master's tests.
dualcap_add_test(master_writer_thread_tests
  SOURCES
    support/scratch_dir.cpp
    test_csv_writer_threads.cpp
  LIBS dualcap::master)
target_include_directories(master_writer_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(master_writer_thread_tests PRIVATE TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")

# The hand-written modelDescription.xml of every test FMU is valid against the FMI 2.0.5 XSD.
set(test_fmus ${CMAKE_CURRENT_SOURCE_DIR}/test_fmus)
dualcap_add_schema_test(master.test_fmus_validate_against_fmi2_schema
  SCHEMA fmi2/fmi2ModelDescription.xsd LABELS master
  FILES ${test_fmus}/dahlquist.xml ${test_fmus}/bouncing_ball.xml ${test_fmus}/feedthrough.xml
        ${test_fmus}/discard.xml ${test_fmus}/coupled_dahlquist.xml)
