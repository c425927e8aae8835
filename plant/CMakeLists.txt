# Header-only planar vocabulary shared by plant, contact and controller.
add_library(dualcap_planar INTERFACE)
add_library(dualcap::planar ALIAS dualcap_planar)
target_include_directories(dualcap_planar INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_planar INTERFACE Eigen3::Eigen)

add_library(dualcap_plant STATIC
  src/parameters.cpp
  src/state.cpp
  src/parameter_fields.cpp
  src/chain.cpp
  src/robot_model.cpp
  src/solver_log.cpp
  src/vector_ops.cpp
  src/cvode_solver.cpp
  src/erk_solver.cpp
  src/integrator.cpp
)
add_library(dualcap::plant ALIAS dualcap_plant)
target_include_directories(dualcap_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_plant PUBLIC dualcap::planar PRIVATE dualcap_sundials)
