# The `vft` executable: parses the command line, wires the parts, prints progress.
file(GLOB VFT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vft ${VFT_CLI_SOURCES})
target_include_directories(vft PRIVATE ${PROJECT_SOURCE_DIR})
# Scripts (e.g. the strip-chart plotter) are run from the source tree.
target_compile_definitions(vft PRIVATE VFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vft PRIVATE vft_core vft_solver vft_db vft_trim vft_flightsim vft_surrogate
                                  vft_sweeps vft_campaigns CLI11::CLI11 nlohmann_json::nlohmann_json
                                  vft_compile_options)
# The coupled-run files compile outside the unity batches, so that adding them did not regroup the
# other files (a regrouping can put two file-local names in one batch).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/compare_command.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/coupled_summary.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
