# ImpactContact: the contact library behind the FMI layer.
add_library(dualcap_fmu_impact_contact STATIC impact_contact.cpp)
target_include_directories(dualcap_fmu_impact_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dualcap_fmu_impact_contact PUBLIC dualcap_fmu_field_unit dualcap::contact)

dualcap_add_fmu(ImpactContact
  SOURCES unit.cpp
  LIBS dualcap_fmu_impact_contact
  EQUATIONS equations.html)
