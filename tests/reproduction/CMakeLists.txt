# The comparison with the paper: statements and their verdict rules on crafted sweeps,
# sweep.csv read back, the variants' settings, and `dualcap reproduce` run as a user runs it.
set(sweep_support ${CMAKE_CURRENT_SOURCE_DIR}/../sweep)
dualcap_add_test(test_reproduction
  SOURCES test_statements.cpp test_sweep_results.cpp test_variants.cpp test_report.cpp ${sweep_support}/support.cpp
  LIBS dualcap::reproduction)
target_include_directories(test_reproduction PRIVATE ${sweep_support})
target_compile_definitions(test_reproduction PRIVATE DUALCAP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/master/capture/sweep/examples")

dualcap_add_test(test_reproduce_cli COST 100 SOURCES test_reproduce_cli.cpp ${sweep_support}/support.cpp LIBS dualcap::reproduction)
target_include_directories(test_reproduce_cli PRIVATE ${sweep_support})
add_dependencies(test_reproduce_cli dualcap)
target_compile_definitions(test_reproduce_cli PRIVATE DUALCAP_EXE="$<TARGET_FILE:dualcap>")
