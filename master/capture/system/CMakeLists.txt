# build/capture.ssp: the capture system as an SSP 1.0 archive (SystemStructure.ssd at the root,
# resources/case1..3.ssv, resources/<unit>.fmu), so other SSP tools open the same system. The
# same files are staged unpacked in build/capture/, where `dualcap simulate
# build/capture/SystemStructure.ssd` runs them in place.
set(stage ${CMAKE_BINARY_DIR}/capture)
set(ssp ${CMAKE_BINARY_DIR}/capture.ssp)
set(cases case1.ssv case2.ssv case3.ssv)

set(copy_commands "")
set(depends ${CMAKE_CURRENT_SOURCE_DIR}/SystemStructure.ssd)
foreach(case ${cases})
  list(APPEND depends ${CMAKE_CURRENT_SOURCE_DIR}/resources/${case})
endforeach()
foreach(unit DualArmPlant ImpactContact CaptureController)
  get_target_property(fmu ${unit}_fmu DUALCAP_FMU_FILE)
  list(APPEND copy_commands COMMAND ${CMAKE_COMMAND} -E copy ${fmu} ${stage}/resources/${unit}.fmu)
  list(APPEND depends ${unit}_fmu ${fmu})
endforeach()

add_custom_command(
  OUTPUT ${ssp}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/resources
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/SystemStructure.ssd ${stage}/SystemStructure.ssd
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/resources ${stage}/resources
  ${copy_commands}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${ssp}
  COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${ssp} --format=zip -- SystemStructure.ssd resources
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  DEPENDS ${depends}
  COMMENT "Packing ${ssp}"
  VERBATIM)
add_custom_target(capture_ssp ALL DEPENDS ${ssp})
