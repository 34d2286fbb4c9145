# Google Benchmark targets. Run: make bench (see README, "Benchmarks").
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE jobs benchmark::benchmark benchmark::benchmark_main)
endforeach()

# Instruction-count drivers for valgrind's callgrind (plain programs; see their first lines).
foreach(name instructions_world_step instructions_small_organisms)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE engine)
endforeach()
# The quiescent seed's genome is a 2016 file: read through io.
add_executable(instructions_quiescent_seed instructions_quiescent_seed.cpp)
target_link_libraries(instructions_quiescent_seed PRIVATE io)
