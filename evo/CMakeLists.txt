# GRNEAT evolution and novelty. Depends on engine only (no MPI, no HDF5).
file(GLOB_RECURSE evo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(evo STATIC ${evo_sources})
target_include_directories(evo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(evo PUBLIC engine)
