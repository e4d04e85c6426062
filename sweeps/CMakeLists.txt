# vft_sweeps: static sweeps, forced oscillations, coupled runs. Sources by name (other parts of the
# sweeps issue add theirs here).
add_library(vft_sweeps STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/fourier.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/forced_oscillation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/static_sweep.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/maneuver_history.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/maneuver_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/maneuver_replay.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupled_flight.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupled_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupled_run_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupled_controls.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupled_compare.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cfd_trim.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cfd_trim_point.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupled_cfd_trim.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupled_surfaces.cpp)
vft_target_defaults(vft_sweeps)
target_link_libraries(vft_sweeps PUBLIC vft_core vft_solver vft_flightsim vft_db)
