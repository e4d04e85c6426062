cmake_minimum_required(VERSION 3.25)
project(vft VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "virtual flight test: CFD aero database, surrogate, 6-DoF screening")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VFT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VFT_WERROR "Treat warnings as errors" ON)
option(VFT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VFT_BUILD_BENCH "Build the Google Benchmark programs" ON)
# Unity build: each target's sources compiled in batches of 8, so that the heavy headers (Eigen,
# GoogleTest, toml++, nlohmann/json, HDF5) are parsed once a batch instead of once a file. It cut
# the CPU time of a test program's build by 3.3x (vft_campaigns_tests: 65.8 -> 19.8 CPU-s), which
# is what keeps CI's two builds within its time on 2 cores. The price: names in anonymous
# namespaces must be unique within a target (docs/architecture.md), and an edit recompiles the
# file's batch. -DVFT_UNITY_BUILD=OFF compiles file by file.
option(VFT_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
if(VFT_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(VftCompileOptions)
include(VftDependencies)
include(VftVersion)

# Parts, in dependency order (see docs/architecture.md for who may use whom).
add_subdirectory(core)
add_subdirectory(solver)
add_subdirectory(db)
add_subdirectory(trim)
add_subdirectory(flightsim)
add_subdirectory(surrogate)
add_subdirectory(sweeps)
add_subdirectory(campaigns)
add_subdirectory(cli)

if(VFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VFT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
