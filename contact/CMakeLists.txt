add_library(dualcap_contact STATIC
  src/tip_contact.cpp
  src/base_proximity.cpp
  src/parameter_fields.cpp
)
add_library(dualcap::contact ALIAS dualcap_contact)
target_include_directories(dualcap_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_contact PUBLIC dualcap::planar)
