# `dualcap`, the one executable: a thin layer over the importer and the capture libraries. It
# alone names flags; the libraries refuse with typed errors that main.cpp words with them.
# A subcommand is a file <name>_command.cpp plus one row in command_table.cpp.
file(GLOB dualcap_cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
# Each subcommand's file names its tables after itself (k<Command>Flags, k<Command>Syntax), so that
# the files compile in batches (CMAKE_UNITY_BUILD, the default) like every other target.
add_executable(dualcap
  main.cpp
  command_table.cpp
  arguments.cpp
  simulate_system.cpp
  ${dualcap_cli_commands}
)
target_include_directories(dualcap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# info and simulate need the importer; case, sweep and merge the sweep library; reproduce the
# reproduction library.
target_link_libraries(dualcap PRIVATE dualcap::master dualcap::scenario dualcap::sweep dualcap::reproduction)
target_compile_definitions(dualcap PRIVATE DUALCAP_VERSION="${PROJECT_VERSION}")
# build/dualcap, where the README's commands, the tests and .ci/run find it.
set_target_properties(dualcap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
