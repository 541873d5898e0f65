# ctest driver for tests/downstream: copies the downstream project to a
# temporary directory outside the source and build trees, configures it
# against the installed package only (CMAKE_PREFIX_PATH, find_package(idapbc
# CONFIG REQUIRED), the spec from the installed share/idapbc/systems), builds
# it, runs its C++ and C99 programs and checks that both print the same numbers.
#   cmake -DPREFIX=<installed prefix> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P downstream.cmake
foreach(var PREFIX SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "downstream.cmake: -D${var}=... is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "downstream: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

# Away from the source tree: the project cannot reach cmake/ or systems/ by
# a relative path, only through the installed package.
run("mktemp" mktemp -d /tmp/idapbc-downstream-XXXXXX)
string(STRIP "${output}" away)
file(COPY ${SOURCE_DIR}/tests/downstream/ DESTINATION ${away}/project)
set(build ${away}/build)

run("configure" ${CMAKE_COMMAND} -S ${away}/project -B ${build} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(READ ${build}/CMakeCache.txt cache)
if(NOT cache MATCHES "idapbc_DIR:PATH=${PREFIX}/")
  message(FATAL_ERROR "downstream: idapbc was not found in ${PREFIX}:\n${cache}")
endif()
run("build" ${CMAKE_COMMAND} --build ${build} -j2)
run("the C++ program" ${build}/controller_cpp)
set(cpp_output "${output}")
run("the C program" ${build}/controller_c)
set(c_output "${output}")

if(NOT cpp_output MATCHES "^u\\* = [-0-9.e]+\n(beta_hat_dot\\[[0-3]\\] = [-0-9.e]+\n)+$")
  message(FATAL_ERROR "downstream: unexpected output of the C++ program:\n${cpp_output}")
endif()
if(NOT cpp_output STREQUAL c_output)
  message(FATAL_ERROR "downstream: the C++ and C targets disagree\nC++:\n${cpp_output}\nC:\n${c_output}")
endif()
message(STATUS "downstream: C++ and C agree\n${cpp_output}")
file(REMOVE_RECURSE ${away})
