# The capture application on top of the importer: the capture system, its in-process twin, the
# paper's cases, sweeps and the reproduction; figures/ holds the Python scripts they call.
add_subdirectory(system)        # build/capture.ssp: the capture system with its three FMUs
add_subdirectory(direct)        # the physics libraries coupled in-process (baseline, quick runs)
add_subdirectory(scenario)      # the paper's cases, outcome rules, run summaries
add_subdirectory(sweep)         # cases, sweeps, shards and figures (dualcap case / sweep / merge)
add_subdirectory(reproduction)  # REPRODUCTION.md: the paper's statements against our sweeps (dualcap reproduce)
