# The control laws alone: no robot model needed.
dualcap_add_test(controller_law_tests
  SOURCES test_path_tracking.cpp test_capture_sequence.cpp test_parameters.cpp test_parameter_fields.cpp
          slope_form_reference.cpp
  LIBS dualcap::controller)

# The controller on the robot model: generalized Jacobian, resolved motion rate control, servo.
dualcap_add_test(controller_robot_tests
  SOURCES test_generalized_jacobian.cpp test_rmrc.cpp test_servo.cpp test_no_allocation.cpp
          robot_fixtures.cpp
  LIBS dualcap::controller)
# test_no_allocation.cpp replaces the global operator new: in a unity build it is compiled on its own (GCC
# would see the counting new and the library's delete in one file and warn of a mismatch).
set_source_files_properties(test_no_allocation.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Timing of CaptureController::step (not a CTest test).
if(benchmark_FOUND)
  add_executable(bench_controller bench_controller.cpp)
  target_link_libraries(bench_controller PRIVATE dualcap::controller benchmark::benchmark)
endif()
