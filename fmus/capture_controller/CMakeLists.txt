# CaptureController: the controller library behind the FMI layer.
add_library(dualcap_fmu_capture_controller STATIC capture_controller_unit.cpp)
target_include_directories(dualcap_fmu_capture_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dualcap_fmu_capture_controller PUBLIC dualcap_fmu_field_unit dualcap::controller)

dualcap_add_fmu(CaptureController
  SOURCES unit.cpp
  LIBS dualcap_fmu_capture_controller
  EQUATIONS equations.html)
