# ctest driver for tests/downstream: configures and builds the downstream
# project against this build's idapbc, runs its C++ and C99 programs and
# checks that both print the same numbers.
#   cmake -DIDAPBC_EXECUTABLE=... -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P downstream.cmake
foreach(var IDAPBC_EXECUTABLE SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "downstream.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "downstream: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run("configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/downstream -B ${WORK_DIR}
    -DCMAKE_BUILD_TYPE=Release -DIDAPBC_EXECUTABLE=${IDAPBC_EXECUTABLE}
    -DIDAPBC_CMAKE_DIR=${SOURCE_DIR}/cmake -DIDAPBC_SPEC=${SOURCE_DIR}/systems/ball_and_beam.toml)
run("build" ${CMAKE_COMMAND} --build ${WORK_DIR} -j2)
run("the C++ program" ${WORK_DIR}/controller_cpp)
set(cpp_output "${output}")
run("the C program" ${WORK_DIR}/controller_c)
set(c_output "${output}")

if(NOT cpp_output MATCHES "^u\\* = [-0-9.e]+\n(beta_hat_dot\\[[0-3]\\] = [-0-9.e]+\n)+$")
  message(FATAL_ERROR "downstream: unexpected output of the C++ program:\n${cpp_output}")
endif()
if(NOT cpp_output STREQUAL c_output)
  message(FATAL_ERROR "downstream: the C++ and C targets disagree\nC++:\n${cpp_output}\nC:\n${c_output}")
endif()
message(STATUS "downstream: C++ and C agree\n${cpp_output}")
file(REMOVE_RECURSE ${WORK_DIR})
