# The installed prefix can be moved: a copy of it in another directory still
# runs the paper case from its shipped spec and compiles a spec that is not
# shipped against its own include/idapbc/system_abi.h (the object's manifest
# records the include directories used), with no source tree involved.
#   cmake -DPREFIX=<installed prefix> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P install_relocatable.cmake
foreach(var PREFIX SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_relocatable.cmake: -D${var}=... is required")
  endif()
endforeach()
include(GNUInstallDirs)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/moved)
file(COPY ${PREFIX} DESTINATION ${WORK_DIR}/moved)  # keeps permissions
get_filename_component(prefix_name ${PREFIX} NAME)
set(moved ${WORK_DIR}/moved/${prefix_name})
set(idapbc ${moved}/${CMAKE_INSTALL_BINDIR}/idapbc)
set(systems ${moved}/${CMAKE_INSTALL_DATADIR}/idapbc/systems)

macro(run expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env IDAPBC_CACHE_DIR=${WORK_DIR}/cache ${idapbc} ${ARGN}
                  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${expected}")
    message(FATAL_ERROR "idapbc ${ARGN}: exit ${rc}, expected ${expected}\nstdout: ${out}\nstderr: ${err}")
  endif()
endmacro()

run(0 --version)
# The paper case from the shipped spec: the compiled-in system, no compiler.
run(0 simulate ${systems}/ball_and_beam.toml --scenario case1 --out ${WORK_DIR}/case1 --no-plot)
if(NOT EXISTS ${WORK_DIR}/case1/adaptive.csv OR NOT EXISTS ${WORK_DIR}/case1/summary.json)
  message(FATAL_ERROR "simulate case1 wrote no results:\n${out}\n${err}")
endif()

# A spec that is not shipped (one more comment line changes its hash).
file(READ ${systems}/ball_and_beam.toml text)
file(WRITE ${WORK_DIR}/mine.toml "# a user's copy\n${text}")
run(0 simulate ${WORK_DIR}/mine.toml --scenario case1 --set t_end=1 --out ${WORK_DIR}/mine --no-plot)
if(NOT err MATCHES "compiling ball_and_beam")
  message(FATAL_ERROR "the modified spec was not compiled:\n${err}")
endif()
file(GLOB_RECURSE manifests ${WORK_DIR}/cache/*.manifest)
list(LENGTH manifests count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one cached object, found: ${manifests}")
endif()
file(STRINGS ${manifests} include_line REGEX "^include ")
if(NOT include_line MATCHES " ${moved}/${CMAKE_INSTALL_INCLUDEDIR}/idapbc$")
  message(FATAL_ERROR "compiled against '${include_line}', not the moved prefix ${moved}")
endif()
if(include_line MATCHES "${SOURCE_DIR}/runtime")
  message(FATAL_ERROR "the moved prefix compiled against the source tree: ${include_line}")
endif()
message(STATUS "relocated prefix works: ${include_line}")
file(REMOVE_RECURSE ${WORK_DIR})
