# Benchmarks (Google Benchmark). Every bench/bench_*.cpp becomes its own
# executable, linked with the generator library, the runtime and the shipped
# systems, so adding a benchmark is adding a file. Run them from the build
# directory, e.g. ./bench/bench_controller (see docs/codegen.md).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(SORT bench_sources)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generator)
  target_compile_definitions(${name} PRIVATE IDAPBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE benchmark::benchmark idapbc_core idapbc_runtime
                        idapbc_builtin_systems idapbc_warnings)
endforeach()
# Every benchmark, so that CI compiles them (scripts/test.sh) without running them.
add_custom_target(idapbc_benchmarks)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_dependencies(idapbc_benchmarks ${name})
endforeach()

if(NOT TARGET bench_controller)
  return()
endif()

# bench_controller times several implementations of the same ball and beam
# step, each in its own translation unit (bench/step_variants.hpp).
set(committed ${PROJECT_SOURCE_DIR}/generated/ball_and_beam)
set(no_cse_dir ${CMAKE_CURRENT_BINARY_DIR}/no_cse)
set(spec ${PROJECT_SOURCE_DIR}/systems/ball_and_beam.toml)
add_custom_command(
  OUTPUT ${no_cse_dir}/ball_and_beam_controller.hpp ${no_cse_dir}/ball_and_beam_plant.hpp
         ${no_cse_dir}/ball_and_beam_jacobian.hpp ${no_cse_dir}/ball_and_beam_system.cpp
         ${no_cse_dir}/check_report.txt
  COMMAND $<TARGET_FILE:idapbc> generate ${spec} -o ${no_cse_dir} --no-cse
  DEPENDS ${spec} idapbc
  COMMENT "idapbc: generating ball_and_beam with --no-cse for bench_controller"
  VERBATIM)

# The generated C++ header, with CSE (committed) and without (built here).
foreach(variant cse no_cse)
  add_library(bench_step_${variant} OBJECT step_generated.cpp)
  target_compile_definitions(bench_step_${variant} PRIVATE BENCH_STEP_FUNCTION=step_generated_${variant})
  target_link_libraries(bench_step_${variant} PRIVATE Eigen3::Eigen idapbc_warnings)
  target_include_directories(bench_step_${variant} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
target_include_directories(bench_step_cse PRIVATE ${committed})
target_include_directories(bench_step_no_cse PRIVATE ${no_cse_dir})
target_sources(bench_step_no_cse PRIVATE ${no_cse_dir}/ball_and_beam_controller.hpp)

set(c_source ${committed}/c/ball_and_beam_controller.c)
set_source_files_properties(${c_source} PROPERTIES LANGUAGE C COMPILE_OPTIONS "-std=c99")
target_sources(bench_controller PRIVATE step_hand.cpp step_generated_c.cpp ${c_source}
               $<TARGET_OBJECTS:bench_step_cse> $<TARGET_OBJECTS:bench_step_no_cse>)
target_include_directories(bench_controller PRIVATE ${committed}/c)
