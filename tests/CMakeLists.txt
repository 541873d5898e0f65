# One Catch2 executable per unit under test (tests/test_<unit>.cpp), plus
# end-to-end tests that drive the `idapbc` command line.
find_package(Catch2 2 REQUIRED)

add_library(idapbc_catch_main STATIC catch_main.cpp)
# Catch2's runner is the costliest file of the build to optimize (36 s at -O3)
# and runs for microseconds per test: compiled unoptimized.
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -O0)
target_link_libraries(idapbc_catch_main PUBLIC Catch2::Catch2)

# Paths the tests need, known at configure time.
set(IDAPBC_TEST_DEFS
  IDAPBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IDAPBC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  IDAPBC_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Test tiers, as ctest labels (every test has one, and a timeout):
#   unit    one stage or runtime unit in-process        ctest -L unit
#   golden  committed generated/ output: reproduced byte for byte, compiled
#           and checked against GiNaC and the physics   ctest -L golden
#   e2e     the real `idapbc` program, CMake scripts, the installed package
#   slow    any of the above that takes about ten seconds or more on two
#           loaded cores (repeatability runs, `simulate` end to end)
# `ctest` without -L (scripts/test.sh) runs every tier.
set(IDAPBC_TIMEOUT_unit 300)
set(IDAPBC_TIMEOUT_golden 300)
set(IDAPBC_TIMEOUT_e2e 600)
set(IDAPBC_TIMEOUT_slow 1800)

# idapbc_test_properties(<test> <tier> [slow]): the tier's label and timeout
# (the slow one when `slow` is given).
function(idapbc_test_properties name tier)
  set(labels ${tier})
  set(timeout ${IDAPBC_TIMEOUT_${tier}})
  if(ARGN STREQUAL "slow")
    list(APPEND labels slow)
    set(timeout ${IDAPBC_TIMEOUT_slow})
  elseif(ARGN)
    message(FATAL_ERROR "idapbc_test_properties(${name}): unexpected ${ARGN}")
  endif()
  if(NOT timeout)
    message(FATAL_ERROR "idapbc_test_properties(${name}): unknown tier '${tier}'")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()

# idapbc_test(<name> TIER <tier> [SLOW] LIBS ...): tests/<name>.cpp as a
# Catch2 executable. A declared test without its source is a configure error.
function(idapbc_test name)
  cmake_parse_arguments(T "SLOW" "TIER" "LIBS" ${ARGN})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    message(FATAL_ERROR "idapbc_test(${name}): tests/${name}.cpp does not exist")
  endif()
  if(NOT T_TIER)
    message(FATAL_ERROR "idapbc_test(${name}): TIER unit|golden|e2e is required")
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE idapbc_catch_main idapbc_warnings ${T_LIBS})
  target_compile_definitions(${name} PRIVATE ${IDAPBC_TEST_DEFS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(slow "")
  if(T_SLOW)
    set(slow slow)
  endif()
  idapbc_test_properties(${name} ${T_TIER} ${slow})
endfunction()

idapbc_test(test_diagnostics TIER unit LIBS idapbc_spec)
idapbc_test(test_spec_loader TIER unit LIBS idapbc_spec)
idapbc_test(test_spec_definitions TIER unit LIBS idapbc_spec)
idapbc_test(test_spec_limits TIER unit LIBS idapbc_spec)
# It asks the build's compilers which macros they predefine.
target_compile_definitions(test_spec_limits PRIVATE IDAPBC_C_COMPILER="${CMAKE_C_COMPILER}"
                           IDAPBC_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
# The fuzzers' seeds and past findings through the harnesses' code (tests/fuzz).
idapbc_test(test_fuzz_corpus TIER unit LIBS idapbc_spec)
idapbc_test(test_zero TIER unit LIBS idapbc_zero)
idapbc_test(test_printer TIER unit LIBS idapbc_emit)
idapbc_test(test_cse TIER unit LIBS idapbc_emit)
idapbc_test(test_horner TIER unit LIBS idapbc_emit)
idapbc_test(test_factored TIER unit LIBS idapbc_emit)
idapbc_test(test_model TIER unit LIBS idapbc_model)
idapbc_test(test_check TIER unit LIBS idapbc_check)
idapbc_test(test_structured TIER unit LIBS idapbc_check)

# The runtime, developed against a hand-written ball and beam table.
add_library(idapbc_hand_ball_and_beam STATIC fixtures/hand_ball_and_beam.cpp)
target_link_libraries(idapbc_hand_ball_and_beam PUBLIC idapbc_runtime PRIVATE idapbc_warnings)
foreach(unit fixture closed_loop integrate metrics plots shared_object simulate_command hardware
             sweep)
  idapbc_test(test_runtime_${unit} TIER unit LIBS idapbc_runtime idapbc_hand_ball_and_beam)
endforeach()

# The closed loop's Jacobian and the stiff integrators on the shipped systems
# (runtime/loop_jacobian.*, runtime/steppers.*).
idapbc_test(test_runtime_jacobian TIER golden LIBS idapbc_runtime idapbc_hand_ball_and_beam
            idapbc_builtin_systems)
idapbc_test(test_runtime_steppers TIER golden LIBS idapbc_runtime idapbc_hand_ball_and_beam
            idapbc_builtin_systems)

# Generated code of every shipped system, compiled with -Werror in C++ and C99,
# against GiNaC and against the physics (tests/test_generated_<system>.cpp).
file(GLOB generated_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_generated_*.cpp)
list(FILTER generated_tests EXCLUDE REGEX "test_generated_(structured|float).cpp$")  # below
foreach(test_source IN LISTS generated_tests)
  get_filename_component(test_name ${test_source} NAME_WE)
  string(REGEX REPLACE "^test_generated_" "" system ${test_name})
  set(dir ${PROJECT_SOURCE_DIR}/generated/${system})
  set(c_source ${dir}/c/${system}_controller.c)
  if(NOT EXISTS ${c_source})  # not generated yet: the golden test reports it
    continue()
  endif()
  add_executable(${test_name} ${test_source} ${c_source})
  set_source_files_properties(${c_source} PROPERTIES LANGUAGE C
                              COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-Werror;-pedantic")
  target_compile_options(${test_name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
  target_include_directories(${test_name} PRIVATE ${dir} ${dir}/c ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${test_name} PRIVATE idapbc_catch_main idapbc_warnings idapbc_core m)
  target_compile_definitions(${test_name} PRIVATE ${IDAPBC_TEST_DEFS})
  add_test(NAME ${test_name} COMMAND ${test_name})
  idapbc_test_properties(${test_name} golden)
endforeach()

# Code of the structured derivation, generated at build time: the ball and
# beam with --derivation structured and the 3-link chain of bench/specs
# (tests/test_generated_structured.cpp).
set(structured_dir ${CMAKE_CURRENT_BINARY_DIR}/structured)
set(structured_sources "")
foreach(case ball_and_beam:${PROJECT_SOURCE_DIR}/systems/ball_and_beam.toml
             nlink3:${PROJECT_SOURCE_DIR}/bench/specs/nlink3.toml)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 system)
  list(GET parts 1 spec)
  set(out ${structured_dir}/${system})
  add_custom_command(
    OUTPUT ${out}/${system}_controller.hpp ${out}/${system}_plant.hpp ${out}/${system}_jacobian.hpp
           ${out}/c/${system}_controller.c ${out}/c/${system}_controller.h
    COMMAND $<TARGET_FILE:idapbc> generate ${spec} -o ${out} --derivation structured
    COMMAND $<TARGET_FILE:idapbc> generate ${spec} -o ${out}/c --target c --derivation structured
    DEPENDS ${spec} idapbc
    COMMENT "idapbc: generating ${system} (structured) for test_generated_structured"
    VERBATIM)
  set_source_files_properties(${out}/c/${system}_controller.c PROPERTIES LANGUAGE C
                              COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-Werror;-pedantic")
  list(APPEND structured_sources ${out}/c/${system}_controller.c ${out}/${system}_controller.hpp
       ${out}/${system}_plant.hpp)
  list(APPEND structured_includes ${out} ${out}/c)
endforeach()
add_executable(test_generated_structured test_generated_structured.cpp ${structured_sources})
target_compile_options(test_generated_structured PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
target_include_directories(test_generated_structured PRIVATE ${structured_includes}
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_generated_structured PRIVATE idapbc_catch_main idapbc_warnings
                      idapbc_core m)
target_compile_definitions(test_generated_structured PRIVATE ${IDAPBC_TEST_DEFS})
add_test(NAME test_generated_structured COMMAND test_generated_structured)
idapbc_test_properties(test_generated_structured golden)

# The C target in float for every shipped system, generated at build time
# and compiled with -Wdouble-promotion (tests/test_generated_float.cpp).
set(float_sources "")
set(float_includes "")
foreach(system ball_and_beam cart_pole inertia_wheel_pendulum pvtol)
  set(spec ${PROJECT_SOURCE_DIR}/systems/${system}.toml)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/float/${system})
  add_custom_command(
    OUTPUT ${out}/${system}_controller.c ${out}/${system}_controller.h
    COMMAND $<TARGET_FILE:idapbc> generate ${spec} -o ${out} --target c --precision float
    DEPENDS ${spec} idapbc
    COMMENT "idapbc: generating ${system} (C, float) for test_generated_float"
    VERBATIM)
  set_source_files_properties(${out}/${system}_controller.c PROPERTIES LANGUAGE C
    COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-Werror;-pedantic;-Wdouble-promotion;-Wfloat-conversion")
  list(APPEND float_sources ${out}/${system}_controller.c)
  list(APPEND float_includes ${out})
endforeach()
add_executable(test_generated_float test_generated_float.cpp ${float_sources})
target_compile_options(test_generated_float PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
target_include_directories(test_generated_float PRIVATE ${float_includes} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_generated_float PRIVATE idapbc_catch_main idapbc_warnings idapbc_core m)
target_compile_definitions(test_generated_float PRIVATE ${IDAPBC_TEST_DEFS})
add_test(NAME test_generated_float COMMAND test_generated_float)
idapbc_test_properties(test_generated_float golden)

# Every shipped system's C99 controller builds for a Cortex-M4F, double and
# float, with -Werror (scripts/cortex-m.sh), where the cross compiler is.
find_program(ARM_GCC arm-none-eabi-gcc)
if(ARM_GCC)
  add_test(NAME cortex_m4_build
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/cortex-m.sh $<TARGET_FILE:idapbc>)
  # Golden: its subject is the generated C99 controllers, built by a cross
  # compiler (so it runs in the Release build, not under the sanitizers).
  idapbc_test_properties(cortex_m4_build golden)
endif()

# Golden: regenerating every shipped spec (systems/<s>.toml with a
# generated/<s>/) reproduces generated/ byte for byte, C++ and C99.
file(GLOB shipped_specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/systems/*.toml)
foreach(spec IN LISTS shipped_specs)
  get_filename_component(system ${spec} NAME_WE)
  set(dir ${PROJECT_SOURCE_DIR}/generated/${system})
  if(IS_DIRECTORY ${dir})
    add_test(NAME golden_${system}_cpp COMMAND $<TARGET_FILE:idapbc> diff ${spec} ${dir})
    add_test(NAME golden_${system}_c COMMAND $<TARGET_FILE:idapbc> diff ${spec} ${dir}/c --target c)
    idapbc_test_properties(golden_${system}_cpp golden)
    idapbc_test_properties(golden_${system}_c golden)
    # Two runs in separate processes write the same bytes (tests/golden_repeatable.cmake).
    add_test(NAME golden_${system}_repeatable
             COMMAND ${CMAKE_COMMAND} -DIDAPBC_EXECUTABLE=$<TARGET_FILE:idapbc>
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSYSTEM=${system}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/golden_${system}_repeatable
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_repeatable.cmake)
    idapbc_test_properties(golden_${system}_repeatable golden slow)
  endif()
endforeach()
# The same for specs that are not shipped: one whose report printed a
# different equal form on every run, and a structured (n = 3) one.
foreach(case iwp_absolute:${CMAKE_CURRENT_SOURCE_DIR}/data/iwp_absolute.toml
             nlink3:${PROJECT_SOURCE_DIR}/bench/specs/nlink3.toml)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 system)
  list(GET parts 1 spec)
  add_test(NAME repeatable_${system}
           COMMAND ${CMAKE_COMMAND} -DIDAPBC_EXECUTABLE=$<TARGET_FILE:idapbc>
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSYSTEM=${system} -DSPEC=${spec} -DRUNS=4
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/repeatable_${system}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_repeatable.cmake)
  idapbc_test_properties(repeatable_${system} golden slow)
endforeach()
# Command-line behaviour checked by CMake scripts (tests/<name>.cmake), each in
# its own scratch directory: diff reports changes, hostile names and failing
# designs write nothing.
foreach(case golden_diff_detects:golden cli_hostile_names:e2e cli_generate_exit_codes:e2e)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 script)
  list(GET parts 1 tier)
  add_test(NAME ${script}
           COMMAND ${CMAKE_COMMAND} -DIDAPBC_EXECUTABLE=$<TARGET_FILE:idapbc>
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSYSTEM=ball_and_beam
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/${script}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/${script}.cmake)
  idapbc_test_properties(${script} ${tier})
endforeach()

# `mpirun -n 2 idapbc sweep` against one process (tests/cli_sweep_mpi.cmake),
# when idapbc is built with MPI and mpiexec is there (CI installs both).
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_sweep_mpi
           COMMAND ${CMAKE_COMMAND} -DIDAPBC_EXECUTABLE=$<TARGET_FILE:idapbc>
                   -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/cli_sweep_mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep_mpi.cmake)
  idapbc_test_properties(cli_sweep_mpi e2e)
endif()

# The installed package: `cmake --install` into a scratch prefix (a fixture),
# then a downstream project copied away from the source tree builds against
# it with find_package(idapbc CONFIG REQUIRED), and a moved copy of the prefix
# still simulates a spec that is not shipped (tests/downstream.cmake,
# tests/install_relocatable.cmake).
set(install_prefix ${CMAKE_CURRENT_BINARY_DIR}/scratch/install/prefix)
set(man_page "")
if(IDAPBC_HELP2MAN)  # cmake/IdapbcInstall.cmake makes idapbc.1 when help2man is there
  set(man_page ${CMAKE_INSTALL_MANDIR}/man1/idapbc.1)
endif()
add_test(NAME install_scratch
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${install_prefix}
                 -DMAN_PAGE=${man_page} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_scratch.cmake)
idapbc_test_properties(install_scratch e2e)
set_tests_properties(install_scratch PROPERTIES FIXTURES_SETUP idapbc_installed)
foreach(script downstream install_relocatable)
  add_test(NAME ${script}
           COMMAND ${CMAKE_COMMAND} -DPREFIX=${install_prefix} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch/${script}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/${script}.cmake)
  idapbc_test_properties(${script} e2e)
  set_tests_properties(${script} PROPERTIES FIXTURES_REQUIRED idapbc_installed)
endforeach()

# Documents whose ```console commands are run, with their documented exit codes
# and output, so they cannot go stale (tests/docs/run_doc_commands.sh).
foreach(doc tutorial sweeps)
  add_test(NAME doc_${doc}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_commands.sh
                   ${PROJECT_SOURCE_DIR}/docs/${doc}.md $<TARGET_FILE:idapbc> ${PROJECT_SOURCE_DIR})
  idapbc_test_properties(doc_${doc} e2e)
endforeach()

# End-to-end tests of the command line (tests/test_cli_*.cpp): they run the
# real executable, whose path CMake passes in.
# The compiler and Eigen let a test compile generated code with extra warnings.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_*.cpp)
get_target_property(test_eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET test_eigen_dirs 0 test_eigen_dir)
foreach(test_source IN LISTS cli_tests)
  get_filename_component(test_name ${test_source} NAME_WE)
  idapbc_test(${test_name} TIER e2e LIBS idapbc_spec nlohmann_json::nlohmann_json)
  target_compile_definitions(${test_name} PRIVATE IDAPBC_EXE="$<TARGET_FILE:idapbc>"
                             IDAPBC_CXX="${CMAKE_CXX_COMPILER}" IDAPBC_EIGEN_DIR="${test_eigen_dir}")
  add_dependencies(${test_name} idapbc)
endforeach()

# `idapbc simulate` end to end (tests/test_simulate_*.cpp), through the real
# executable; the cached-compile tests build into a temporary cache.
file(GLOB simulate_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_simulate_*.cpp)
foreach(test_source IN LISTS simulate_tests)
  get_filename_component(test_name ${test_source} NAME_WE)
  idapbc_test(${test_name} TIER e2e SLOW LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(${test_name} PRIVATE IDAPBC_EXE="$<TARGET_FILE:idapbc>")
  add_dependencies(${test_name} idapbc)
endforeach()

# Every test has a tier and a timeout: a test added without them is a
# configure error, not a test that hangs CI or escapes `ctest -L`.
get_property(all_tests DIRECTORY PROPERTY TESTS)
foreach(test IN LISTS all_tests)
  get_test_property(${test} LABELS labels)
  get_test_property(${test} TIMEOUT timeout)
  if(NOT labels OR NOT timeout)
    message(FATAL_ERROR "test ${test} has no tier label or no timeout (idapbc_test_properties)")
  endif()
endforeach()
