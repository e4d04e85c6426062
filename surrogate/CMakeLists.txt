# vft_surrogate: Ceres-fitted aero models from the database (docs/surrogate.md).
add_library(vft_surrogate STATIC
  bspline.cpp
  gaussian_process.cpp
  model.cpp
  fit.cpp
  model_file.cpp
  daveml_export.cpp
  jsbsim_export.cpp
  database_source.cpp
  spec.cpp
  store_increments.cpp
  suggest.cpp)
vft_target_defaults(vft_surrogate)
target_link_libraries(vft_surrogate PUBLIC vft_core vft_db nlohmann_json::nlohmann_json
                                    PRIVATE Ceres::ceres)
