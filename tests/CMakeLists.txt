# GoogleTest suites, one executable per part folder, discovered into CTest with labels:
#   unit        fast, no external services (ctest -L unit)
#   mpi         run under mpirun at 1 and 2 ranks
#   validation  against published reference data (../shared/validation copies in data/)
#   verification  the solver against exact and manufactured solutions on refined meshes: long
#               numerical runs, left out of the sanitizer stage (`make test-sanitize` runs -L unit),
#               where Debug + ASan makes them 50 times slower (a manufactured-solution sweep took
#               over 10 minutes); the same code paths run there in the smaller unit tests
#   slurm       need the local SLURM started by scripts/slurm-local
#   integration campaigns run end to end by the vft executable with real solver cases (local
#               executor, SIGKILL and resume trials), and the database under real `vft db`
#               processes (8 concurrent ingests, SIGKILL trials): like verification, left out of
#               the sanitizer stage, where each case's `vft solve` runs 50 times slower
include(GoogleTest)

# vft_add_gtest(<name> LABELS <labels...> SOURCES <files...> LIBS <targets...>)
function(vft_add_gtest name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()  # a suite whose folder has no tests yet
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                                        vft_compile_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VFT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES LABELS "${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
  if("unit" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY VFT_UNIT_TEST_TARGETS ${name})
  endif()
endfunction()

# vft_add_mpi_gtest(<name> RANKS <n...> SOURCES <files...> LIBS <targets...>): one CTest test per
# rank count (<name>.np<n>, label mpi) running the whole GoogleTest binary under mpiexec. The
# binary's main (tests/support/mpi_gtest_main.cpp) initializes MPI and prints from rank 0 only.
function(vft_add_mpi_gtest name)
  cmake_parse_arguments(ARG "" "" "RANKS;SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    return()  # a suite whose folder has no tests yet
  endif()
  add_executable(${name} ${ARG_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/mpi_gtest_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} MPI::MPI_CXX GTest::gtest GTest::gmock
                                        vft_compile_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VFT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  foreach(n ${ARG_RANKS})
    add_test(NAME ${name}.np${n}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe
                     ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    # Open MPI refuses root without these (CI and fresh machines run as root).
    set_tests_properties(${name}.np${n} PROPERTIES LABELS mpi PROCESSORS ${n} TIMEOUT 300
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
endfunction()

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
vft_add_gtest(vft_core_tests LABELS unit SOURCES ${CORE_TEST_SOURCES} LIBS vft_core)

# The third-party libraries link together and work in one program.
vft_add_gtest(vft_dependency_tests LABELS unit
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/deps/test_dependencies.cpp
  LIBS vft_core vft_hdf5 vft_metis Ceres::ceres PkgConfig::NLOPT SQLite::SQLite3
       pugixml::pugixml nlohmann_json::nlohmann_json CLI11::CLI11)

# MPI itself at 1 and 2 ranks (collectives, non-blocking point-to-point).
vft_add_mpi_gtest(vft_mpi_dependency_tests RANKS 1 2
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/deps/test_mpi.cpp LIBS MPI::MPI_CXX)

# The vft executable end to end (error messages, exit codes, example files).
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
vft_add_gtest(vft_cli_tests LABELS unit SOURCES ${CLI_TEST_SOURCES} LIBS vft_core)
add_dependencies(vft_cli_tests vft)
target_compile_definitions(vft_cli_tests PRIVATE VFT_EXECUTABLE="$<TARGET_FILE:vft>")

# flightsim: unit tests (tests/flightsim/*.cpp) and validation against published check cases
# (tests/flightsim/validation/*.cpp).
file(GLOB FLIGHTSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flightsim/*.cpp)
vft_add_gtest(vft_flightsim_tests LABELS unit SOURCES ${FLIGHTSIM_TEST_SOURCES}
  LIBS vft_flightsim)
file(GLOB FLIGHTSIM_VALIDATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/flightsim/validation/*.cpp)
vft_add_gtest(vft_flightsim_validation_tests LABELS validation
  SOURCES ${FLIGHTSIM_VALIDATION_SOURCES} LIBS vft_flightsim nlohmann_json::nlohmann_json)

# flightsim/screening: loadout matrix file, increments, flags, thread independence and `vft
# screen` through the executable with its rerun campaign through `vft campaign plan` (unit,
# tests/flightsim/screening/*.cpp); the departure parameters against the F-16 reference data
# (validation, tests/flightsim/screening/validation).
file(GLOB SCREENING_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/flightsim/screening/*.cpp)
vft_add_gtest(vft_screening_tests LABELS unit SOURCES ${SCREENING_TEST_SOURCES}
  LIBS vft_flightsim vft_campaigns vft_surrogate)
if(TARGET vft_screening_tests)
  add_dependencies(vft_screening_tests vft)
  target_compile_definitions(vft_screening_tests PRIVATE VFT_EXECUTABLE="$<TARGET_FILE:vft>")
endif()
file(GLOB SCREENING_VALIDATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/flightsim/screening/validation/*.cpp)
vft_add_gtest(vft_screening_validation_tests LABELS validation
  SOURCES ${SCREENING_VALIDATION_SOURCES} LIBS vft_flightsim)

# trim: unit tests (tests/trim/*.cpp) and the published trims (tests/trim/validation/*.cpp). The
# trims are computed on flightsim's aircraft through trim's own interface.
file(GLOB TRIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/trim/*.cpp)
vft_add_gtest(vft_trim_tests LABELS unit SOURCES ${TRIM_TEST_SOURCES} LIBS vft_trim vft_flightsim)
file(GLOB TRIM_VALIDATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/trim/validation/*.cpp)
vft_add_gtest(vft_trim_validation_tests LABELS validation SOURCES ${TRIM_VALIDATION_SOURCES}
  LIBS vft_trim vft_flightsim)

# solver: one executable per folder so that each area builds and runs on its own.
#   tests/solver/mesh        mesh readers and writers, mesh checks (unit)
#   tests/solver/dual        median-dual preprocessing (unit)
#   tests/solver/physics     fluxes, boundary conditions, gradients, limiter (unit)
#   tests/solver/linalg      block-sparse matrix, ILU(0), GMRES (unit)
#   tests/solver/geometry    parametric aircraft and CAD to meshes with Gmsh (unit)
#   tests/solver             the steady solver: free stream, far-field relaxation (unit)
#   tests/solver/verification  wedge (oblique shock) and manufactured solutions (verification)
#   tests/solver/mpi         partitioning, halo exchange, rank-count invariance (mpi, 1 and 2 ranks)
#   tests/solver/validation  NACA 0012, ONERA M6, wedge (validation)
foreach(area mesh dual physics linalg geometry)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver/${area}/*.cpp)
  vft_add_gtest(vft_solver_${area}_tests LABELS unit SOURCES ${_sources} LIBS vft_solver)
endforeach()
# The example fighter's meshes (10-60 s each): verification, out of the sanitizer stage.
file(GLOB GEOMETRY_VERIFICATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/solver/geometry/verification/*.cpp)
vft_add_gtest(vft_solver_geometry_verification_tests LABELS verification
  SOURCES ${GEOMETRY_VERIFICATION_SOURCES} LIBS vft_solver)
file(GLOB SOLVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.cpp)
# The solver calls MPI even on one rank: these suites use the MPI test main (singleton MPI).
set(MPI_TEST_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/support/mpi_gtest_main.cpp)
if(SOLVER_TEST_SOURCES)
  vft_add_gtest(vft_solver_tests LABELS unit SOURCES ${SOLVER_TEST_SOURCES} ${MPI_TEST_MAIN}
    LIBS vft_solver)
endif()
file(GLOB SOLVER_VERIFICATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/solver/verification/*.cpp)
if(SOLVER_VERIFICATION_SOURCES)
  vft_add_gtest(vft_solver_verification_tests LABELS verification
    SOURCES ${SOLVER_VERIFICATION_SOURCES} ${MPI_TEST_MAIN} LIBS vft_solver)
endif()
file(GLOB SOLVER_MPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver/mpi/*.cpp)
vft_add_mpi_gtest(vft_solver_mpi_tests RANKS 1 2 SOURCES ${SOLVER_MPI_TEST_SOURCES}
  LIBS vft_solver)
# solver/coupling: the external-control interface, its time loop and checkpoint, a user
# controller in C built here as a shared library and loaded through the C ABI.
add_library(vft_test_pitch_controller MODULE
  ${CMAKE_CURRENT_SOURCE_DIR}/solver/coupling/controller/pitch_controller.c)
target_include_directories(vft_test_pitch_controller PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(vft_test_pitch_controller PRIVATE m)
file(GLOB SOLVER_COUPLING_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/solver/coupling/*.cpp)
# Label verification: 3.4 s at -O2, but one test alone ran 270 s in the sanitizer stage's -O0
# ASan build (the steady start of each run), which kept CI past its 30 minutes.
vft_add_gtest(vft_solver_coupling_tests LABELS verification
  SOURCES ${SOLVER_COUPLING_TEST_SOURCES} ${MPI_TEST_MAIN} LIBS vft_solver)
if(TARGET vft_solver_coupling_tests)
  add_dependencies(vft_solver_coupling_tests vft_test_pitch_controller)
  target_compile_definitions(vft_solver_coupling_tests PRIVATE
    VFT_TEST_CONTROLLER_PATH="$<TARGET_FILE:vft_test_pitch_controller>")
endif()
file(GLOB SOLVER_VALIDATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/solver/validation/*.cpp)
if(SOLVER_VALIDATION_SOURCES)
  vft_add_gtest(vft_solver_validation_tests LABELS validation
    SOURCES ${SOLVER_VALIDATION_SOURCES} ${MPI_TEST_MAIN} LIBS vft_solver)
endif()

# db: schema, ingest, query, export, integrity check (unit; the DAVE-ML export is read back with
# flightsim's reader), and the acceptance tests with real `vft db ...` processes: 8 concurrent
# ingests, SIGKILL trials, the CLI (tests/db/processes, VFT_EXECUTABLE).
file(GLOB DB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/db/*.cpp)
vft_add_gtest(vft_db_tests LABELS unit SOURCES ${DB_TEST_SOURCES} LIBS vft_db vft_flightsim)
file(GLOB DB_PROCESS_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/db/processes/*.cpp)
# Label integration: they start hundreds of vft processes (8 concurrent ingests of 1,000 shards,
# 20 SIGKILL trials), 6 minutes under the sanitizers; the sanitizer stage covers the same ingest
# code in-process through vft_db_tests.
vft_add_gtest(vft_db_process_tests LABELS integration SOURCES ${DB_PROCESS_TEST_SOURCES}
  LIBS vft_db)
if(TARGET vft_db_process_tests)
  add_dependencies(vft_db_process_tests vft)
  target_compile_definitions(vft_db_process_tests PRIVATE VFT_EXECUTABLE="$<TARGET_FILE:vft>")
endif()

# campaigns: campaign files, expansion, cost model, status and sbatch scripts (test_*.cpp, unit);
# the executors end to end through the vft executable (test_cli_*.cpp, integration); a real single-node
# SLURM (test_slurm_*.cpp, label slurm, started by scripts/slurm-local).
file(GLOB CAMPAIGNS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/test_*.cpp)
set(CAMPAIGNS_CLI_TEST_SOURCES ${CAMPAIGNS_TEST_SOURCES})
set(CAMPAIGNS_SLURM_TEST_SOURCES ${CAMPAIGNS_TEST_SOURCES})
list(FILTER CAMPAIGNS_TEST_SOURCES EXCLUDE REGEX "/test_(cli|slurm)_[^/]*\\.cpp$")
list(FILTER CAMPAIGNS_CLI_TEST_SOURCES INCLUDE REGEX "/test_cli_[^/]*\\.cpp$")
list(FILTER CAMPAIGNS_SLURM_TEST_SOURCES INCLUDE REGEX "/test_slurm_[^/]*\\.cpp$")
vft_add_gtest(vft_campaigns_tests LABELS unit SOURCES ${CAMPAIGNS_TEST_SOURCES}
  LIBS vft_campaigns)
vft_add_gtest(vft_campaigns_cli_tests LABELS integration SOURCES ${CAMPAIGNS_CLI_TEST_SOURCES}
  LIBS vft_campaigns)
vft_add_gtest(vft_campaigns_slurm_tests LABELS slurm SOURCES ${CAMPAIGNS_SLURM_TEST_SOURCES}
  LIBS vft_campaigns)
foreach(suite vft_campaigns_cli_tests vft_campaigns_slurm_tests)
  if(TARGET ${suite})
    add_dependencies(${suite} vft)
    target_compile_definitions(${suite} PRIVATE VFT_EXECUTABLE="$<TARGET_FILE:vft>")
  endif()
endforeach()

# The module boundaries of DESIGN.md hold on every #include.
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layering)
set_tests_properties(layering PROPERTIES LABELS unit)
# No name is defined file-locally in two files of one unity target (such files compile until a
# new file regroups the batches); the check itself is shown to fail on a clash.
add_test(NAME unity_names COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-unity-names
  ${PROJECT_SOURCE_DIR})
add_test(NAME unity_names_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/check_unity_names_selftest.sh)
set_tests_properties(unity_names unity_names_selftest PROPERTIES LABELS unit)

# surrogate: B-spline models, fit, model file, export (tests/surrogate/*.cpp, unit) and the
# known-data acceptance and the flown maneuvers on the F-16 tables (tests/surrogate/validation).
file(GLOB SURROGATE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/surrogate/*.cpp)
vft_add_gtest(vft_surrogate_tests LABELS unit SOURCES ${SURROGATE_TEST_SOURCES}
  LIBS vft_surrogate vft_flightsim pugixml::pugixml)
file(GLOB SURROGATE_VALIDATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/surrogate/validation/*.cpp)
vft_add_gtest(vft_surrogate_validation_tests LABELS validation
  SOURCES ${SURROGATE_VALIDATION_SOURCES} LIBS vft_surrogate vft_flightsim)

# sweeps: the first-harmonic fit, dynamic derivatives and motion keys (tests/sweeps/*.cpp, unit);
# forced pitch oscillations of the NACA 0012 against Theodorsen and the quasi-steady limit
# (tests/sweeps/validation); a moving-mesh run at 1 and 2 ranks (tests/sweeps/mpi).
file(GLOB SWEEPS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/*.cpp)
vft_add_gtest(vft_sweeps_tests LABELS unit SOURCES ${SWEEPS_TEST_SOURCES} ${MPI_TEST_MAIN}
  LIBS vft_sweeps)
# The coupled flights (flightsim flying on CFD loads, restart, predictor-corrector) and the
# coupled-run file: seconds at -O2 but minutes each in the sanitizer stage's -O0 build, so they
# are verification, out of that stage.
file(GLOB SWEEPS_VERIFICATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/verification/*.cpp)
vft_add_gtest(vft_sweeps_verification_tests LABELS verification
  SOURCES ${SWEEPS_VERIFICATION_SOURCES} ${MPI_TEST_MAIN} LIBS vft_sweeps)
file(GLOB SWEEPS_VALIDATION_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/validation/*.cpp)
vft_add_gtest(vft_sweeps_validation_tests LABELS validation
  SOURCES ${SWEEPS_VALIDATION_SOURCES} ${MPI_TEST_MAIN} LIBS vft_sweeps)
file(GLOB SWEEPS_MPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/mpi/*.cpp)
vft_add_mpi_gtest(vft_sweeps_mpi_tests RANKS 1 2 SOURCES ${SWEEPS_MPI_TEST_SOURCES}
  LIBS vft_sweeps)

# vft_unit_tests builds just what `ctest -L unit` runs (every suite labelled unit, and vft, which
# the CLI suites call): the sanitizer stage builds this target, not the validation, verification,
# integration, MPI and SLURM programs it never runs. Deferred to the end of this file, so that it
# sees every suite wherever in the file it is added.
function(vft_add_unit_tests_target)
  get_property(_unit_targets GLOBAL PROPERTY VFT_UNIT_TEST_TARGETS)
  add_custom_target(vft_unit_tests)
  add_dependencies(vft_unit_tests ${_unit_targets} vft)
endfunction()
cmake_language(DEFER CALL vft_add_unit_tests_target)
# `vft surrogate ...` through the executable (tests/surrogate/cli, unit: a few seconds).
file(GLOB SURROGATE_CLI_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/surrogate/cli/*.cpp)
vft_add_gtest(vft_surrogate_cli_tests LABELS unit SOURCES ${SURROGATE_CLI_TEST_SOURCES}
  LIBS vft_surrogate vft_flightsim pugixml::pugixml)
if(TARGET vft_surrogate_cli_tests)
  add_dependencies(vft_surrogate_cli_tests vft)
  target_compile_definitions(vft_surrogate_cli_tests PRIVATE VFT_EXECUTABLE="$<TARGET_FILE:vft>")
endif()
# `vft report` end to end, the page opened in headless Chromium (tests/report; label report, one
# label: vft_add_gtest passes LABELS to gtest_discover_tests, where a second would be read as a
# property name; not unit, so the sanitizer stage leaves it out).
file(GLOB REPORT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
vft_add_gtest(vft_report_tests LABELS report SOURCES ${REPORT_TEST_SOURCES}
  LIBS vft_db vft_flightsim)
if(TARGET vft_report_tests)
  add_dependencies(vft_report_tests vft)
  target_compile_definitions(vft_report_tests PRIVATE VFT_EXECUTABLE="$<TARGET_FILE:vft>")
endif()
# Every example file under examples/ is run by the test suite at a coarse setting (tests/examples:
# the examples no other suite runs, through the vft executable; label integration).
file(GLOB EXAMPLES_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.cpp)
vft_add_gtest(vft_examples_tests LABELS integration SOURCES ${EXAMPLES_TEST_SOURCES} LIBS vft_core)
if(TARGET vft_examples_tests)
  add_dependencies(vft_examples_tests vft)
  target_compile_definitions(vft_examples_tests PRIVATE VFT_EXECUTABLE="$<TARGET_FILE:vft>")
endif()
