# Benchmarks (Google Benchmark). Every bench/bench_*.cpp becomes its own
# executable, so adding a benchmark is adding a file.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(SORT bench_sources)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE benchmark::benchmark idapbc_warnings)
endforeach()
