# The paper's scenarios: outcome rules, run summaries, runs on the in-process path.
add_library(dualcap_scenario STATIC
  src/outcome.cpp
  src/run_summary.cpp
  src/capture_run.cpp
  src/trajectory_points.cpp
  src/direct_run.cpp
  src/paper_cases.cpp
  src/coupling_accuracy.cpp
)
add_library(dualcap::scenario ALIAS dualcap_scenario)
target_include_directories(dualcap_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_scenario PUBLIC dualcap::direct)
