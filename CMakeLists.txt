cmake_minimum_required(VERSION 3.25)
project(idapbc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(IDAPBC_WERROR "Treat warnings as errors" OFF)
option(IDAPBC_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(IDAPBC_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(IDAPBC_SANITIZE "Build everything with AddressSanitizer and UBSan (scripts/sanitize.sh)" OFF)
option(IDAPBC_FUZZ "Also build the libFuzzer harnesses of tests/fuzz (clang; implies IDAPBC_SANITIZE)" OFF)
option(IDAPBC_UNITY_BUILD "Compile each library's sources in batches (the CI builds: scripts/test.sh)" OFF)
# 0 puts all of a library in one batch: every pair of its files is then
# checked for clashing file-local names, whichever files a batch of 8 joins.
set(IDAPBC_UNITY_BATCH_SIZE 8 CACHE STRING "Files per unity batch (IDAPBC_UNITY_BUILD)")

if(IDAPBC_FUZZ)
  # The harnesses live in the sanitizer build: one clang build serves the
  # sanitized tests and the fuzzers (scripts/sanitize.sh, scripts/fuzz.sh).
  set(IDAPBC_SANITIZE ON CACHE BOOL "" FORCE)
endif()
if(IDAPBC_SANITIZE)
  # Directory-wide, so the generated-code tests are covered too; but not in
  # CMAKE_CXX_FLAGS, which the runtime hands to the compiler that builds a
  # user's system at run time (that shared object is loaded uninstrumented).
  # -fno-sanitize-recover: undefined behaviour fails the test, not a log line.
  # GCC 12 reports -Wmaybe-uninitialized inside <regex> and <functional>
  # once ASan instruments them (false positives of its own headers); with
  # -Werror they would stop the build, so that one warning is off here.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
if(IDAPBC_SANITIZE OR IDAPBC_FUZZ)
  # Compile toml++'s parser into our code (header-only) so that the
  # sanitizers and the fuzzer see inside it, not only the prebuilt library.
  set_property(TARGET tomlplusplus::tomlplusplus PROPERTY INTERFACE_COMPILE_OPTIONS
               -DTOML_HEADER_ONLY=1)
endif()
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# `idapbc sweep`: runs in parallel on every core (oneTBB), and across
# machines with MPI when it is installed (optional: without it, --shard and
# `sweep merge` still split a sweep).
find_package(TBB REQUIRED)
find_package(MPI COMPONENTS C)
# SUNDIALS CVODE: the BDF integrator of `--integrator cvode` (runtime/cvode_stepper.cpp).
find_package(SUNDIALS 6 REQUIRED CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)

# One place for the project's warning policy; every target links this.
add_library(idapbc_warnings INTERFACE)
target_compile_options(idapbc_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${IDAPBC_WERROR}>:-Werror>)

include(cmake/IdapbcGenerate.cmake)

# idapbc_unity(<target>): with IDAPBC_UNITY_BUILD, the target's sources are
# compiled eight to a translation unit. A library's files then share the
# parsing and the inline instantiations of GiNaC, Eigen, fmt and JSON: about
# 45% less compile time for the runtime, which is most of what CI waits for.
# The price is that two files of one library may not define the same name
# with internal linkage; shared helpers go in a header of their own.
function(idapbc_unity target)
  if(IDAPBC_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                          UNITY_BUILD_BATCH_SIZE ${IDAPBC_UNITY_BATCH_SIZE})
  endif()
endfunction()

add_subdirectory(generator)
add_subdirectory(runtime)
add_subdirectory(generated)
add_subdirectory(generator/cli)
include(cmake/IdapbcInstall.cmake)

if(IDAPBC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(IDAPBC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(IDAPBC_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
