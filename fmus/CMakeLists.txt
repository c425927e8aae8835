# FMI 2.0 Co-Simulation export: one layer implements the FMI API, each unit is a thin
# adapter of a physics library that declares its variables once.

# ---- The layer: declarations, units, GUID (linked into the units and the generators)
add_library(dualcap_fmu_framework STATIC
  framework/src/model.cpp
  framework/src/units.cpp
  framework/src/fingerprint.cpp
  framework/src/resource_uri.cpp
)
add_library(dualcap::fmu_framework ALIAS dualcap_fmu_framework)
target_include_directories(dualcap_fmu_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/framework/include)
target_link_libraries(dualcap_fmu_framework PUBLIC dualcap::planar)  # dualcap::FieldError

# ---- The FMI 2.0 entry points, the state machine and the FMU state: inside every .so
add_library(dualcap_fmu_entry OBJECT
  framework/src/fmi2_functions.cpp
  framework/src/instance.cpp
  framework/src/fmu_state.cpp
)
target_include_directories(dualcap_fmu_entry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/framework/src)
target_link_libraries(dualcap_fmu_entry PUBLIC dualcap_fmu_framework)

# ---- Build-time generator of modelDescription.xml and documentation/index.html
add_library(dualcap_fmu_describe STATIC
  describe/model_description_writer.cpp
  describe/documentation_writer.cpp
)
target_include_directories(dualcap_fmu_describe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/describe)
target_link_libraries(dualcap_fmu_describe PUBLIC dualcap_fmu_framework tinyxml2::tinyxml2)
add_library(dualcap_fmu_describe_main OBJECT describe/describe_main.cpp)
target_link_libraries(dualcap_fmu_describe_main PUBLIC dualcap_fmu_describe)

# ---- Packer
add_executable(dualcap_fmu_pack tools/fmu_pack.cpp)
target_link_libraries(dualcap_fmu_pack PRIVATE libzip::zip)

include(cmake/DualcapAddFmu.cmake)

# ---- The three units, their parameters declared from the physics libraries' tables (common/field_unit.hpp)
add_library(dualcap_fmu_field_unit INTERFACE)
target_include_directories(dualcap_fmu_field_unit INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(dualcap_fmu_field_unit INTERFACE dualcap_fmu_framework dualcap::planar)
add_subdirectory(dual_arm_plant)
add_subdirectory(impact_contact)
add_subdirectory(capture_controller)
