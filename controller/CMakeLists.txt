add_library(dualcap_controller STATIC
  src/path_tracking.cpp
  src/grasp.cpp
  src/capture_sequence.cpp
  src/controller_parameters.cpp
  src/parameter_fields.cpp
  src/capture_controller.cpp
)
add_library(dualcap::controller ALIAS dualcap_controller)
target_include_directories(dualcap_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_controller PUBLIC dualcap::plant)
