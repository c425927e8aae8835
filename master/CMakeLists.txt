# The master: the FMI 2.0 importer and, on top of it, the capture application and the CLI `dualcap`.
#   importer/   the generic FMI 2.0 / SSP 1.0 importer (library dualcap_master)
#   system/capture/ is the capture system's description, packed into capture.ssp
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

add_subdirectory(system/capture)  # build/capture.ssp: the capture system with its three FMUs

add_subdirectory(direct)    # the physics libraries coupled in-process (baseline, quick runs)
add_subdirectory(scenario)  # the paper's cases, outcome rules, run summaries
add_subdirectory(sweep)     # cases, sweeps, shards and figures (dualcap case / sweep / merge)
add_subdirectory(reproduction)  # REPRODUCTION.md: the paper's statements against our sweeps (dualcap reproduce)
