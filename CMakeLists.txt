cmake_minimum_required(VERSION 3.25)
project(dualcap VERSION 0.1.0
        DESCRIPTION "Impact-based capture of a spinning target by a dual-arm space robot, as FMI 2.0 co-simulation units"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every static library ends up inside an FMU shared object: position independent,
# and hidden by default so that a binary exports only what it marks for export.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(DUALCAP_WERROR "Treat compiler warnings as errors" OFF)
option(DUALCAP_BUILD_TESTS "Build the test suites" ON)
option(DUALCAP_BENCHMARKS "Build the Google Benchmark micro-benchmarks beside the tests (bench_*)" ON)
add_compile_options(-Wall -Wextra -Wpedantic)
if(DUALCAP_WERROR)
  add_compile_options(-Werror)
endif()
# Unity builds by default: CMake joins up to 8 sources of a target into one compilation, so each
# header is parsed once per batch. A first Release build of everything takes 5 min instead of
# 8 min 50 s on 2 cores. -DCMAKE_UNITY_BUILD=OFF suits incremental work (an edited file then
# recompiles alone); the sources keep their file-local names unique within a target so that
# both ways build. The sources are included into one another, so GCC's -Wsubobject-linkage,
# meant for headers, would fire on every class that holds a file-local helper type.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON CACHE BOOL "Join each target's sources into batches (a faster first build)")
endif()
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage>)
endif()

# ---- Dependencies: Debian 12 packages only; each failure names the package to install.
function(dualcap_missing what package)
  message(FATAL_ERROR "dualcap: ${what} not found. Install the Debian package '${package}' "
                      "(or run: sudo .ci/install-deps).")
endfunction()

find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  dualcap_missing("Eigen 3.4" libeigen3-dev)
endif()

# SUNDIALS' own CMake package drags in MPI, PETSc and OpenMP; the static archives of the
# integrator packages are self-contained (they carry NVECTOR_SERIAL and the dense solvers),
# so they are linked directly. Static, because they go inside the FMU binaries.
find_path(SUNDIALS_INCLUDE_DIR sundials/sundials_context.h)
find_library(SUNDIALS_CVODE_STATIC libsundials_cvode.a)
find_library(SUNDIALS_ARKODE_STATIC libsundials_arkode.a)
if(NOT SUNDIALS_INCLUDE_DIR OR NOT SUNDIALS_CVODE_STATIC OR NOT SUNDIALS_ARKODE_STATIC)
  dualcap_missing("SUNDIALS 6.4 (headers and static CVODE/ARKODE archives)" libsundials-dev)
endif()
file(STRINGS "${SUNDIALS_INCLUDE_DIR}/sundials/sundials_config.h" _sundials_version
     REGEX "#define SUNDIALS_VERSION ")
if(NOT _sundials_version MATCHES "\"6\\.")
  message(FATAL_ERROR "dualcap: SUNDIALS 6.x required, found ${_sundials_version} (Debian 12: libsundials-dev)")
endif()
add_library(dualcap_sundials INTERFACE)
target_include_directories(dualcap_sundials SYSTEM INTERFACE "${SUNDIALS_INCLUDE_DIR}")
target_link_libraries(dualcap_sundials INTERFACE "${SUNDIALS_CVODE_STATIC}" "${SUNDIALS_ARKODE_STATIC}" m)

# libzip through pkg-config: Debian's CMake package for it also demands the zip command-line
# tools (zipcmp, zipmerge, ziptool), which we do not use.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP QUIET IMPORTED_TARGET GLOBAL libzip)
if(NOT LIBZIP_FOUND)
  dualcap_missing("libzip" libzip-dev)
endif()
add_library(libzip::zip INTERFACE IMPORTED GLOBAL)
target_link_libraries(libzip::zip INTERFACE PkgConfig::LIBZIP)
# libmatio: the MATLAB (MAT 5) result files.
pkg_check_modules(MATIO QUIET IMPORTED_TARGET GLOBAL matio)
if(NOT MATIO_FOUND)
  dualcap_missing("libmatio" libmatio-dev)
endif()
find_package(tinyxml2 QUIET CONFIG)
if(NOT tinyxml2_FOUND)
  dualcap_missing("tinyxml2" libtinyxml2-dev)
endif()
find_package(Threads REQUIRED)

# Link-time optimization, in Release builds, of what goes inside the FMUs: the physics
# libraries, the FMI layer and the units inline across their static libraries (3 % of a
# communication step on either path, the same results bit for bit; docs/PERFORMANCE.md, ninth
# pass). Not for the master and the tests: GCC 12 reports false -Wstringop-overflow warnings in
# std::string concatenations under LTO, and their share of a step is small.
option(DUALCAP_LTO "Link-time optimization of the physics libraries and the FMUs (Release)" ON)
set(dualcap_lto OFF)
if(DUALCAP_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT dualcap_lto OUTPUT dualcap_lto_message LANGUAGES C CXX)
  if(NOT dualcap_lto)
    message(STATUS "dualcap: no link-time optimization with this toolchain: ${dualcap_lto_message}")
  endif()
endif()

# ---- The architecture: one folder per concept.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ${dualcap_lto})
add_subdirectory(plant)       # robot + target rigid-body dynamics (Eq. 1), SUNDIALS integration
add_subdirectory(contact)     # tip-target contact (Eqs. 2-9), target-base distance
add_subdirectory(controller)  # path tracking (Eqs. 10-22), capture sequence (Sec. 4.2)
add_subdirectory(fmus)        # FMI 2.0 co-simulation export layer and the three units
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE OFF)
add_subdirectory(master)      # FMI 2.0 importer, systems, CLI `dualcap`

if(DUALCAP_BUILD_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    dualcap_missing("GoogleTest" libgtest-dev)
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()
