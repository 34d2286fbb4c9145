# Files: job files (TOML), genome files (JSON), HDF5 store, messages (Boost.Serialization).
file(GLOB_RECURSE io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(io STATIC ${io_sources})
target_include_directories(io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(io PUBLIC evo toml11::toml11 nlohmann_json::nlohmann_json
                      Boost::serialization HDF5::HDF5)
