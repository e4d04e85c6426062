# Third-party dependencies: Debian 12 packages only (installed by scripts/install-deps).
# Nothing is downloaded at build time.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)        # Debian: <toml++/toml.h>, target tomlplusplus::tomlplusplus
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(pugixml REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Ceres REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

# Parallel HDF5 (the openmpi flavour): point FindHDF5 at the MPI wrapper's installation.
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "vft needs the parallel (MPI) HDF5: apt-get install libhdf5-openmpi-dev")
endif()
add_library(vft_hdf5 INTERFACE)
target_include_directories(vft_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
# Parallel HDF5 headers include mpi.h.
target_link_libraries(vft_hdf5 INTERFACE ${HDF5_LIBRARIES} MPI::MPI_C)
target_compile_definitions(vft_hdf5 INTERFACE ${HDF5_DEFINITIONS})

# METIS ships no CMake config in Debian.
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(vft_metis INTERFACE)
target_include_directories(vft_metis SYSTEM INTERFACE ${METIS_INCLUDE_DIR})
target_link_libraries(vft_metis INTERFACE ${METIS_LIBRARY})

# Gmsh's C++ API (libgmsh-dev) ships gmsh.h and libgmsh.so but no CMake config.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(vft_gmsh INTERFACE)
target_include_directories(vft_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(vft_gmsh INTERFACE ${GMSH_LIBRARY})

if(VFT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VFT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
