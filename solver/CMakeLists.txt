# vft_solver: MPI finite-volume Euler solver on the median dual: mesh I/O (mesh/), dual-mesh
# preprocessing (dual/), METIS partitioning and halo exchange (parallel/), flux and boundary
# physics (physics/), block-sparse linear algebra (linalg/), the steady implicit driver (steady/)
# and mesh generation with Gmsh (geometry/). See docs/solver.md.
file(GLOB_RECURSE VFT_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vft_solver STATIC ${VFT_SOLVER_SOURCES})
vft_target_defaults(vft_solver)
target_link_libraries(vft_solver PUBLIC vft_core MPI::MPI_CXX PRIVATE vft_metis vft_hdf5 vft_gmsh)
# dlopen of user controllers (solver/coupling/shared_library_controller.cpp). The coupling files
# compile outside the unity batches, so adding them did not regroup the other files (regrouped,
# solver/parallel's two file-local check_mpi met in one batch).
target_link_libraries(vft_solver PRIVATE ${CMAKE_DL_LIBS})
file(GLOB VFT_SOLVER_COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/coupling/*.cpp)
set_source_files_properties(${VFT_SOLVER_COUPLING_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
