# FMI export layer and units. The layer is tested on a test-only toy unit, through
# its packaged .fmu, the way an importer uses it; the three units likewise, and against their
# physics libraries.

# ---- Test-only toy unit, packed like the real ones but never shipped
add_library(dualcap_test_toy STATIC toy/oscillator.cpp toy/toy_oscillator.cpp)
target_include_directories(dualcap_test_toy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/toy)
target_link_libraries(dualcap_test_toy PUBLIC dualcap_fmu_framework)
dualcap_add_fmu(ToyOscillator
  SOURCES toy/unit.cpp
  LIBS dualcap_test_toy
  EQUATIONS toy/equations.html
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})

# ---- Our own importer and checks (independent of master/)
add_library(dualcap_test_importer STATIC importer.cpp checks.cpp)
target_include_directories(dualcap_test_importer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dualcap_test_importer PUBLIC dualcap_fmu_framework libzip::zip
                      tinyxml2::tinyxml2 ${CMAKE_DL_LIBS} Threads::Threads)
get_target_property(_toy_fmu ToyOscillator_fmu DUALCAP_FMU_FILE)
target_compile_definitions(dualcap_test_importer PUBLIC
  DUALCAP_SCHEMA_DIR_DEFAULT="${DUALCAP_SCHEMA_DIR}"
  DUALCAP_TOY_FMU="${_toy_fmu}")

dualcap_add_test(fmus_layer
  SOURCES test_layer_description.cpp test_layer_calling_sequence.cpp test_layer_state.cpp
          test_layer_threads.cpp test_layer_binary.cpp test_layer_declarations.cpp
  LIBS dualcap_test_importer dualcap_test_toy)
add_dependencies(fmus_layer ToyOscillator_fmu)

# ---- The three units, packaged, against their physics libraries
get_target_property(_plant_fmu DualArmPlant_fmu DUALCAP_FMU_FILE)
get_target_property(_contact_fmu ImpactContact_fmu DUALCAP_FMU_FILE)
get_target_property(_controller_fmu CaptureController_fmu DUALCAP_FMU_FILE)
dualcap_add_test(fmus_units
  SOURCES test_units_description.cpp test_units_binary.cpp test_units_state.cpp
          test_units_threads.cpp test_units_parameters.cpp test_plant_fmu.cpp
          test_contact_fmu.cpp test_controller_fmu.cpp test_units_coupled.cpp
          test_units_blocks.cpp
  LIBS dualcap_test_importer dualcap::plant dualcap::contact dualcap::controller)
target_compile_definitions(fmus_units PRIVATE
  DUALCAP_PLANT_FMU="${_plant_fmu}"
  DUALCAP_CONTACT_FMU="${_contact_fmu}"
  DUALCAP_CONTROLLER_FMU="${_controller_fmu}")
add_dependencies(fmus_units DualArmPlant_fmu ImpactContact_fmu CaptureController_fmu)

# Allocation count of the per-step path: its own executable, because it interposes malloc.
dualcap_add_test(fmus_allocation
  SOURCES test_units_allocation.cpp
  LIBS dualcap_test_importer)
set_target_properties(fmus_allocation PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(fmus_allocation PRIVATE
  DUALCAP_PLANT_FMU="${_plant_fmu}"
  DUALCAP_CONTACT_FMU="${_contact_fmu}"
  DUALCAP_CONTROLLER_FMU="${_controller_fmu}")
add_dependencies(fmus_allocation DualArmPlant_fmu ImpactContact_fmu CaptureController_fmu)
