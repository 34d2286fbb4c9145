# Fuzz targets (docs/bad-input.md, "Fuzzing"): the job-file reader, the genome readers and the
# HDF5 readers must never crash whatever the bytes. Each target is built with the plain mutation
# loop of mutation_driver.cpp (any compiler), or with libFuzzer under -DBENTHIC_FUZZ=ON (clang:
# `cmake --preset fuzz`). Seeds: the shipped job and genome files; for the HDF5 readers, the
# files of a tiny experiment that the fixture fuzz_corpus makes with the built benthic.
# Label `fuzz`: a short bounded run of each (about 10 s), in the default suite.
set(fuzz_text_targets job_file genome)
set(fuzz_hdf5_targets run_file checkpoint experiment_file trajectory)
set(fuzz_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)

file(GLOB job_seeds ${PROJECT_SOURCE_DIR}/jobs/*.toml ${PROJECT_SOURCE_DIR}/tests/data/jobs/*.toml)
file(GLOB genome_seeds ${PROJECT_SOURCE_DIR}/tests/data/genomes/*.json)
file(COPY ${job_seeds} DESTINATION ${fuzz_seeds}/job_file)
file(COPY ${genome_seeds} DESTINATION ${fuzz_seeds}/genome)

# The short run of each in ctest, in seconds.
set(fuzz_seconds_job_file 8)
set(fuzz_seconds_genome 8)
set(fuzz_seconds_run_file 12)
set(fuzz_seconds_checkpoint 10)
set(fuzz_seconds_experiment_file 8)
set(fuzz_seconds_trajectory 10)

if(BENTHIC_BUILD_TESTS OR BENTHIC_FUZZ)
  add_test(NAME fuzz_corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.sh
                                    $<TARGET_FILE:benthic> ${fuzz_seeds}/hdf5)
  set_tests_properties(fuzz_corpus PROPERTIES LABELS "fuzz" FIXTURES_SETUP fuzz_corpus TIMEOUT 300)
endif()

foreach(target ${fuzz_text_targets} ${fuzz_hdf5_targets})
  if(target IN_LIST fuzz_hdf5_targets)
    set(source fuzz_hdf5.cpp)
    set(seed_dir ${fuzz_seeds}/hdf5/${target})
  else()
    set(source fuzz_${target}.cpp)
    set(seed_dir ${fuzz_seeds}/${target})
  endif()
  if(BENTHIC_FUZZ)
    add_executable(fuzz_${target} ${source})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    # libFuzzer writes what it finds into its first corpus directory: a scratch one, not the seeds.
    set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${target})
    file(MAKE_DIRECTORY ${work_corpus})
    # -timeout: above the 60 s a read in a child may take (io/h5/isolation.hpp).
    set(short_run fuzz_${target} -max_total_time=${fuzz_seconds_${target}} -seed=1
                  -rss_limit_mb=4096 -timeout=100 ${work_corpus} ${seed_dir})
    # libhdf5 itself leaks a few blocks on some damaged files (LeakSanitizer: 3,392 bytes in 8
    # objects allocated inside libhdf5_serial.so.103 for one checkpoint): not ours to fix.
    if(target IN_LIST fuzz_hdf5_targets)
      list(APPEND short_run -detect_leaks=0)
    endif()
  else()
    add_executable(fuzz_${target} ${source} mutation_driver.cpp)
    set(short_run fuzz_${target} --seconds ${fuzz_seconds_${target}} --seed 1 ${seed_dir})
    # The HDF5 targets with a 256 MiB data cap (not under ASan, whose shadow memory counts
    # against it): damaged variable-length lengths then fail at once instead of zeroing GiBs.
    if(target IN_LIST fuzz_hdf5_targets AND NOT BENTHIC_SANITIZE)
      list(APPEND short_run --timeout 20 --memory-mb 256)
    endif()
  endif()
  target_link_libraries(fuzz_${target} PRIVATE io)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  if(target IN_LIST fuzz_hdf5_targets)
    target_compile_definitions(fuzz_${target} PRIVATE BENTHIC_FUZZ_READER="${target}")
  endif()
  add_test(NAME fuzz_${target} COMMAND ${short_run} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_${target} PROPERTIES LABELS "fuzz" TIMEOUT 120)
  if(target IN_LIST fuzz_hdf5_targets)
    set_tests_properties(fuzz_${target} PROPERTIES FIXTURES_REQUIRED fuzz_corpus)
    # A reading child gets 2 s, not 60 (io/h5/isolation.hpp): the inputs on which libhdf5 loops
    # then cost 2 s each. Under ASan, abort_on_error: a report in the reading child then ends in
    # SIGABRT, whose handler names the frame (io/h5/crash_site.hpp), not in a bare exit status.
    if(BENTHIC_FUZZ OR BENTHIC_SANITIZE)
      set_tests_properties(fuzz_${target} PROPERTIES ENVIRONMENT
                                                     "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;BENTHIC_HDF5_READ_SECONDS=2")
    else()
      set_tests_properties(fuzz_${target} PROPERTIES ENVIRONMENT "BENTHIC_HDF5_READ_SECONDS=2")
    endif()
  endif()
endforeach()

# tools/fuzz-campaign.sh --table, the summary docs/bad-input.md shows of the long campaign.
add_test(NAME fuzz_campaign_table COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_table_test.sh
                                          ${PROJECT_SOURCE_DIR})
set_tests_properties(fuzz_campaign_table PROPERTIES LABELS "fuzz" TIMEOUT 60)
