# The master: a real FMI 2.0 co-simulation importer and the CLI `dualcap`.
#   fmi/        archive unpacking, private temporary directory, dlopen, fmi2 calls (Instance)
#   io/         result files written atomically, paths removed at signal time
#   model/      modelDescription.xml -> typed model
#   input/      --set start values, --input tables
#   observer/   observers: CSV writer, in-memory recorder
#   algorithm/  communication grid and the run loop over a Simulation
#   simulation/ a single FMU as a Simulation
#   ssp/        SystemStructure.ssd / .ssv / .ssp -> typed system structure
#   system/     a system checked against its FMUs, its stepping order, SystemSimulation;
#               system/capture/ is the capture system's description, packed into capture.ssp
#   cli/        the `dualcap` executable, a thin layer over dualcap_master
add_library(dualcap_master STATIC
  fmi/archive.cpp
  fmi/errors.cpp
  fmi/fmi2_functions.cpp
  fmi/fmu.cpp
  fmi/instance.cpp
  fmi/log.cpp
  fmi/resource_uri.cpp
  fmi/shared_library.cpp
  fmi/temp_dir.cpp
  io/signal_cleanup.cpp
  io/atomic_file.cpp
  io/text_out.cpp
  io/mat_file.cpp
  model/model_description.cpp
  model/parse_model_description.cpp
  model/value_text.cpp
  input/input_table.cpp
  input/start_values.cpp
  observer/csv_writer.cpp
  observer/mat_writer.cpp
  observer/recorder.cpp
  algorithm/communication_grid.cpp
  algorithm/step_checks.cpp
  algorithm/run.cpp
  simulation/single_fmu.cpp
  ssp/xml_reader.cpp
  ssp/parse_parameter_set.cpp
  ssp/parse_system_structure.cpp
  ssp/system_package.cpp
  system/dependency_graph.cpp
  system/stepping_order.cpp
  system/system.cpp
  system/system_simulation.cpp
)
add_library(dualcap::master ALIAS dualcap_master)
target_include_directories(dualcap_master PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_master PRIVATE libzip::zip tinyxml2::tinyxml2 PkgConfig::MATIO ${CMAKE_DL_LIBS})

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
