# DualArmPlant: the plant library behind the FMI layer.
add_library(dualcap_fmu_dual_arm_plant STATIC dual_arm_plant.cpp)
target_include_directories(dualcap_fmu_dual_arm_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dualcap_fmu_dual_arm_plant PUBLIC dualcap_fmu_field_unit dualcap::plant)

dualcap_add_fmu(DualArmPlant
  SOURCES unit.cpp
  LIBS dualcap_fmu_dual_arm_plant
  EQUATIONS equations.html)
