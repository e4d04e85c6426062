# vft_db: the aero database: SQLite index, HDF5 bulk data, provenance, query, export, integrity
# check (see docs/database.md). nlohmann_json is public: the result shard (db/result_shard.hpp)
# carries free-form JSON (motion, solver options, convergence summary).
file(GLOB_RECURSE VFT_DB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vft_db STATIC ${VFT_DB_SOURCES})
vft_target_defaults(vft_db)
target_link_libraries(vft_db PUBLIC vft_core nlohmann_json::nlohmann_json
                             PRIVATE SQLite::SQLite3 OpenSSL::Crypto vft_hdf5 fmt::fmt)
