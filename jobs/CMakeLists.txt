# The experiment layer and the `benthic` command line.
file(GLOB_RECURSE jobs_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER jobs_sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(jobs STATIC ${jobs_sources})
target_include_directories(jobs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jobs PUBLIC io MPI::MPI_CXX CLI11::CLI11)
target_compile_definitions(jobs PUBLIC BENTHIC_VERSION="${PROJECT_VERSION}"
                           BENTHIC_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(benthic main.cpp)
target_link_libraries(benthic PRIVATE jobs)
