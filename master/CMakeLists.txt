# The master: the FMI 2.0 importer and, on top of it, the capture application and the CLI `dualcap`.
#   importer/   the generic FMI 2.0 / SSP 1.0 importer (library dualcap_master)
#   capture/    the capture application: its system (packed into capture.ssp), cases, sweeps, figures
#   cli/        the `dualcap` executable, a thin layer over dualcap_master
add_subdirectory(importer)

# A subcommand is a file cli/<name>_command.cpp plus one row in cli/command_table.cpp.
file(GLOB dualcap_cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_command.cpp)
add_executable(dualcap
  cli/main.cpp
  cli/command_table.cpp
  cli/arguments.cpp
  cli/simulate_system.cpp
  ${dualcap_cli_commands}
)
target_include_directories(dualcap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(dualcap PRIVATE dualcap::master dualcap::scenario)
target_compile_definitions(dualcap PRIVATE DUALCAP_VERSION="${PROJECT_VERSION}")
# Each subcommand's file names its tables after itself (k<Command>Flags, k<Command>Syntax), so that
# the files compile in batches (CMAKE_UNITY_BUILD, the default) like every other target.
set_target_properties(dualcap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_subdirectory(capture)   # the capture application: system, cases, sweeps, reproduction, figures
