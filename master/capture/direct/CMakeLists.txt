# In-process coupling of the physics libraries: the "direct path" baseline and the engine of
# quick library-level runs (same sample-and-hold and order as the co-simulation), stepped by the
# master's loop like the capture system.
add_library(dualcap_direct STATIC
  src/setup.cpp
  src/unit_parameters.cpp
  src/direct_simulation.cpp
  src/in_process_simulation.cpp
)
add_library(dualcap::direct ALIAS dualcap_direct)
target_include_directories(dualcap_direct PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_direct PUBLIC dualcap::plant dualcap::contact dualcap::controller dualcap::master)
