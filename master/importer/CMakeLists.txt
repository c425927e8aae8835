# The generic FMI 2.0 co-simulation and SSP 1.0 importer: it runs FMUs we did not write as well
# as ours. Headers in include/dualcap/master/<area>/, sources in src/<area>/:
#   fmi/        archive unpacking, private temporary directory, dlopen, fmi2 calls (Instance)
#   io/         result files written atomically, paths removed at signal time
#   model/      modelDescription.xml -> typed model
#   input/      --set start values, --input tables
#   observer/   observers: CSV and MAT writers, in-memory recorder
#   algorithm/  communication grid and the run loop over a Simulation
#   simulation/ a single FMU as a Simulation
#   ssp/        SystemStructure.ssd / .ssv / .ssp -> typed system structure
#   system/     a system checked against its FMUs, its stepping order, SystemSimulation
add_library(dualcap_master STATIC
  src/fmi/archive.cpp
  src/fmi/errors.cpp
  src/fmi/fmi2_functions.cpp
  src/fmi/fmu.cpp
  src/fmi/instance.cpp
  src/fmi/log.cpp
  src/fmi/resource_uri.cpp
  src/fmi/shared_library.cpp
  src/fmi/temp_dir.cpp
  src/io/signal_cleanup.cpp
  src/io/atomic_file.cpp
  src/io/text_out.cpp
  src/io/mat_file.cpp
  src/model/model_description.cpp
  src/model/parse_model_description.cpp
  src/model/value_text.cpp
  src/input/input_table.cpp
  src/input/start_values.cpp
  src/observer/csv_writer.cpp
  src/observer/mat_writer.cpp
  src/observer/recorder.cpp
  src/algorithm/communication_grid.cpp
  src/algorithm/step_checks.cpp
  src/algorithm/run.cpp
  src/simulation/single_fmu.cpp
  src/ssp/xml_reader.cpp
  src/ssp/parse_parameter_set.cpp
  src/ssp/parse_system_structure.cpp
  src/ssp/system_package.cpp
  src/system/dependency_graph.cpp
  src/system/stepping_order.cpp
  src/system/system.cpp
  src/system/system_simulation.cpp
)
add_library(dualcap::master ALIAS dualcap_master)
target_include_directories(dualcap_master PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dualcap_master PRIVATE libzip::zip tinyxml2::tinyxml2 PkgConfig::MATIO ${CMAKE_DL_LIBS})
