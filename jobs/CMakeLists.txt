# The experiment layer and the `benthic` command line.
include(GNUInstallDirs)
file(GLOB_RECURSE jobs_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER jobs_sources EXCLUDE REGEX ".*/main\\.cpp$")

# The installed layout: <prefix>/bin/benthic and its scripts in <prefix>/share/benthic/scripts.
# The binary finds them by this path relative to its own directory (jobs/cli/shipped_scripts.cpp);
# the build tree keeps a copy at the same place relative to build/.../jobs/benthic.
set(benthic_scripts_destination ${CMAKE_INSTALL_DATADIR}/benthic/scripts)
file(RELATIVE_PATH benthic_scripts_from_binary ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${benthic_scripts_destination})

add_library(jobs STATIC ${jobs_sources})
target_include_directories(jobs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jobs PUBLIC io MPI::MPI_CXX CLI11::CLI11)
target_compile_definitions(jobs PUBLIC BENTHIC_VERSION="${PROJECT_VERSION}"
                           BENTHIC_SCRIPTS_FROM_BINARY="${benthic_scripts_from_binary}")

add_executable(benthic main.cpp)
target_link_libraries(benthic PRIVATE jobs)

# The build tree's copy of the scripts, refreshed whenever one changes.
file(GLOB benthic_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.py)
set(build_scripts_directory ${CMAKE_CURRENT_BINARY_DIR}/${benthic_scripts_from_binary})
set(build_scripts)
foreach(script ${benthic_scripts})
  get_filename_component(name ${script} NAME)
  add_custom_command(OUTPUT ${build_scripts_directory}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${script} ${build_scripts_directory}/${name}
                     DEPENDS ${script})
  list(APPEND build_scripts ${build_scripts_directory}/${name})
endforeach()
add_custom_target(benthic_scripts ALL DEPENDS ${build_scripts})
add_dependencies(benthic benthic_scripts)

# cmake --install BUILD --prefix P: P/bin/benthic, P/share/benthic/{jobs,scripts,docs}.
file(GLOB benthic_job_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
install(TARGETS benthic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${benthic_scripts} DESTINATION ${benthic_scripts_destination})
install(FILES ${benthic_job_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/benthic/jobs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/benthic/docs)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/benthic/docs)
