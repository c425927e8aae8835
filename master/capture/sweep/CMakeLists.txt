# Cases, sweeps and their figures: parameter names, grids, Monte Carlo designs, shards,
# the pluggable run engines, sweep.csv, and the calls of the figure scripts in ../figures/.
add_library(dualcap_sweep STATIC
  src/text.cpp
  src/result_mat.cpp
  src/run_spec.cpp
  src/parameter_table.cpp
  src/capture_parameters.cpp
  src/design_lines.cpp
  src/grid.cpp
  src/design.cpp
  src/design_text.cpp
  src/monte_carlo.cpp
  src/shard.cpp
  src/run_engine.cpp
  src/direct_engine.cpp
  src/fmu_engine.cpp
  src/trajectory_csv.cpp
  src/sweep_table.cpp
  src/row_check.cpp
  src/progress.cpp
  src/resume_check.cpp
  src/row_appender.cpp
  src/worker_pool.cpp
  src/sweep_runner.cpp
  src/case_run.cpp
  src/merge.cpp
  src/figures.cpp
  src/isolation.cpp
  src/interruption.cpp
)
add_library(dualcap::sweep ALIAS dualcap_sweep)
target_include_directories(dualcap_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_sweep PUBLIC dualcap::scenario dualcap::master Threads::Threads)
# The scripts stay in the source tree: a build runs the figure code that is checked in.
target_compile_definitions(dualcap_sweep PRIVATE
  DUALCAP_FIGURES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../figures"
  # The FMU engine's default system: the build's capture system, staged unpacked with its FMUs.
  DUALCAP_CAPTURE_SYSTEM="${CMAKE_BINARY_DIR}/capture/SystemStructure.ssd")
# Whatever links the FMU engine needs the FMUs and the staged system built.
add_dependencies(dualcap_sweep capture_ssp)
