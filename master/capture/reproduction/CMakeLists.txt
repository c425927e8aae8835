# The comparison with the paper: the sub-sweeps that test the plausible causes of a
# difference, the paper's statements evaluated on sweep results, and REPRODUCTION.md.
add_library(dualcap_reproduction STATIC
  src/variants.cpp
  src/sweep_results.cpp
  src/statements.cpp
  src/report.cpp
)
add_library(dualcap::reproduction ALIAS dualcap_reproduction)
target_include_directories(dualcap_reproduction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_reproduction PUBLIC dualcap::sweep)
