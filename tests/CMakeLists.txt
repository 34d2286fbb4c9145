# One test executable per *_test.cpp file, so that a test file is built and run on its own.
# Labels: the module folder (engine, evo, io, jobs) plus `unit`; files named *_slow_test.cpp get
# `slow` instead of `unit` and are left out of the everyday suite (`make test`).
include(GoogleTest)

function(benthic_add_test_dir dir lib)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${dir}_${name})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE ${lib} GTest::gtest_main GTest::gmock)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE
      BENTHIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BENTHIC_BINARY_DIR="${PROJECT_BINARY_DIR}")
    if(name MATCHES "_slow_test$")
      set(labels "${dir};slow")
    elseif(name MATCHES "_paraview_test$")
      set(labels "${dir};paraview")
    else()
      set(labels "${dir};unit")
    endif()
    # Files named mpi_*_test.cpp only mean something under mpirun: registered below, not here.
    if(NOT name MATCHES "^mpi_")
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
      # Labels are set by a script of our own that CTest reads after the discovered tests:
      # gtest_discover_tests(PROPERTIES LABELS "evo;slow") flattens the list on its way to the
      # discovery step, which made the label evo and a property named slow.
      set(label_script "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
      file(WRITE "${label_script}" "if(${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
      set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_script}")
    endif()
  endforeach()
endfunction()

benthic_add_test_dir(engine engine)
benthic_add_test_dir(evo evo)
benthic_add_test_dir(io io)
benthic_add_test_dir(jobs jobs)
# The model against the 2016 program's own outcomes (tests/data/reference-2016).
benthic_add_test_dir(fidelity jobs)
# Label `paraview`: a real ParaView reads the trajectories (skipped when it is not installed).
benthic_add_test_dir(paraview io)

# Tests that run the `benthic` program need it built first.
get_property(benthic_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(target ${benthic_test_targets})
  if(target MATCHES "^jobs_")
    add_dependencies(${target} benthic)
  endif()
endforeach()

# Label `slurm`: the cluster/ scripts on a real single-node SLURM started on this machine
# (tests/cluster/README.md). Exit status 77 (not root, packages missing) is a skip.
add_test(NAME cluster_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh
                                    $<TARGET_FILE:benthic>)
set_tests_properties(cluster_slurm PROPERTIES LABELS "cluster;slurm" SKIP_RETURN_CODE 77
                                              RUN_SERIAL TRUE TIMEOUT 900)

if(BENTHIC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# A full disk for real: `benthic run` on a 2 MiB tmpfs (needs root to mount; 77 is a skip).
add_test(NAME jobs_disk_full COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/jobs/disk_full_test.sh
                                     $<TARGET_FILE:benthic> ${PROJECT_SOURCE_DIR})
set_tests_properties(jobs_disk_full PROPERTIES LABELS "jobs;unit" SKIP_RETURN_CODE 77 TIMEOUT 300)
if(BENTHIC_SANITIZE)  # the engine is about a hundred times slower there
  set_tests_properties(jobs_disk_full PROPERTIES TIMEOUT 1800)
endif()

# Installed to a temporary prefix from a copy of the build tree's rules, the copy deleted, then
# used from another directory (77 is a skip: no Python with h5py and matplotlib).
add_test(NAME jobs_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/jobs/install_test.sh
                                   ${PROJECT_BINARY_DIR})
set_tests_properties(jobs_install PROPERTIES LABELS "jobs;unit" SKIP_RETURN_CODE 77 TIMEOUT 300)

# MPI tests (label `mpi`): the farm under mpirun. The farm's gtest executable runs with 3 ranks
# (rank 0 tests, the others serve as workers); tests/jobs/mpi_ranks_test.sh runs `benthic`
# itself with 1, 2 and 3 ranks. Open MPI needs to be told it may run as root and oversubscribe
# the cores (2 cores here); other MPIs ignore these variables. RUN_SERIAL: ranks compete with
# other tests for the cores otherwise.
set(benthic_mpi_environment
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)
add_test(NAME jobs_mpi_farm_3_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:jobs_mpi_farm_test> ${MPIEXEC_POSTFLAGS})
# Two farms at once on the halves of 4 ranks (MPI_Comm_split), each storing what a serial run does.
add_test(NAME jobs_mpi_split_farms
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 4 ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:jobs_mpi_split_farms_test> ${MPIEXEC_POSTFLAGS})
foreach(mode ranks shutdown signals)
  add_test(NAME jobs_mpi_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/jobs/mpi_ranks_test.sh ${mode}
                   $<TARGET_FILE:benthic> ${MPIEXEC_EXECUTABLE})
endforeach()
set_tests_properties(jobs_mpi_farm_3_ranks jobs_mpi_split_farms jobs_mpi_ranks jobs_mpi_shutdown jobs_mpi_signals
                     PROPERTIES LABELS "jobs;mpi" ENVIRONMENT "${benthic_mpi_environment}"
                                RUN_SERIAL TRUE TIMEOUT 600)
