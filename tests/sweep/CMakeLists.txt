# Cases, sweeps, shards and figures. test_sweep runs the library in-process;
# test_sweep_cli runs the dualcap executable as a user does (and the figure scripts).
dualcap_add_test(test_sweep
  SOURCES test_parameter_table.cpp test_grid.cpp test_shard.cpp test_monte_carlo.cpp
          test_trajectory.cpp test_sweep_runner.cpp test_merge.cpp test_row_check.cpp test_fmu_engine.cpp test_system_names.cpp
          test_figures.cpp
          support.cpp
  LIBS dualcap::sweep)

dualcap_add_test(test_sweep_cli COST 50 SOURCES test_cli.cpp support.cpp LIBS dualcap::sweep)
add_dependencies(test_sweep_cli dualcap)
target_compile_definitions(test_sweep_cli PRIVATE DUALCAP_EXE="$<TARGET_FILE:dualcap>")

# Its own binary: it replaces the global operator new to count allocations.
dualcap_add_test(test_sweep_allocation SOURCES test_allocation.cpp support.cpp LIBS dualcap::sweep)
# test_allocation.cpp replaces the global operator new: in a unity build it is compiled on its own (GCC
# would see the counting new and the library's delete in one file and warn of a mismatch).
set_source_files_properties(test_allocation.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Reads the source tree: which headers the sweep and reproduction files reach.
dualcap_add_test(test_sweep_layering SOURCES test_layering.cpp)
target_compile_definitions(test_sweep_layering PRIVATE DUALCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
