# The master: the FMI 2.0 importer and, on top of it, the capture application and the CLI
# `dualcap`; map in README.md.
add_subdirectory(importer)  # the generic FMI 2.0 / SSP 1.0 importer (library dualcap_master)
add_subdirectory(capture)   # the capture application: system, cases, sweeps, reproduction, figures
add_subdirectory(cli)       # the `dualcap` executable (build/dualcap)
