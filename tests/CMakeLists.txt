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
    else()
      set(labels "${dir};unit")
    endif()
    gtest_discover_tests(${target} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

benthic_add_test_dir(engine engine)
benthic_add_test_dir(evo evo)
benthic_add_test_dir(io io)
benthic_add_test_dir(jobs jobs)

if(BENTHIC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
