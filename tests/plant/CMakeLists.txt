# Kinematics and dynamics of the robot model against independent computations.
dualcap_add_test(plant_model_tests
  SOURCES test_parameters.cpp test_parameter_fields.cpp test_kinematics.cpp test_dynamics.cpp
          test_generalized_jacobian.cpp test_initial_state.cpp reference_kinematics.cpp
  LIBS dualcap::plant)

# Time integration: invariants, snapshot/restore, threads, failures, agreement of the methods.
dualcap_add_test(plant_integrator_tests
  SOURCES test_conservation.cpp test_integrator.cpp test_vector_ops.cpp
  LIBS dualcap::plant)
# test_vector_ops.cpp checks the integrator's own vector operations against SUNDIALS'.
target_include_directories(plant_integrator_tests PRIVATE ${PROJECT_SOURCE_DIR}/plant/src)
target_link_libraries(plant_integrator_tests PRIVATE dualcap_sundials)

# The per-step path allocates nothing. Its own executable: it replaces the C allocator.
dualcap_add_test(plant_allocation_tests
  SOURCES test_no_allocation.cpp
  LIBS dualcap::plant)

# Timing and accuracy of the integrator backends (not a CTest test): docs/INTEGRATOR.md.
if(benchmark_FOUND)
  add_executable(bench_plant bench_plant.cpp)
  target_link_libraries(bench_plant PRIVATE dualcap::plant benchmark::benchmark)
endif()
