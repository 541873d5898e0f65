# `idapbc diff` must notice a changed and a missing file: exit 1 and a unified
# diff naming them, and exit 0 on an untouched copy. Runs on a copy of the
# committed generated/<SYSTEM> in WORK_DIR.
#   cmake -DIDAPBC_EXECUTABLE=... -DSOURCE_DIR=<repo> -DSYSTEM=ball_and_beam -DWORK_DIR=... -P golden_diff_detects.cmake
foreach(var IDAPBC_EXECUTABLE SOURCE_DIR SYSTEM WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "golden_diff_detects.cmake: -D${var}=... is required")
  endif()
endforeach()
set(spec ${SOURCE_DIR}/systems/${SYSTEM}.toml)
set(header ${WORK_DIR}/${SYSTEM}_controller.hpp)

function(diff_of dir expected_rc)
  execute_process(COMMAND ${IDAPBC_EXECUTABLE} diff ${spec} ${dir} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "idapbc diff ${dir}: exit ${rc}, expected ${expected_rc}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(COPY ${SOURCE_DIR}/generated/${SYSTEM}/ DESTINATION ${WORK_DIR} PATTERN c EXCLUDE)
diff_of(${WORK_DIR} 0)
if(NOT output STREQUAL "")
  message(FATAL_ERROR "idapbc diff printed output for identical files:\n${output}")
endif()

# One changed line: the diff removes it and inserts the generated one.
file(READ ${header} text)
string(FIND "${text}" "inline constexpr int n = " at)
if(at EQUAL -1)
  message(FATAL_ERROR "${header} has no 'inline constexpr int n = ' line to alter")
endif()
string(REGEX REPLACE "inline constexpr int n = ([0-9]+);" "inline constexpr int n = 99;" altered "${text}")
file(WRITE ${header} "${altered}")
diff_of(${WORK_DIR} 1)
string(REGEX MATCH "inline constexpr int n = ([0-9]+);" original "${text}")
foreach(expected
    "--- ${header}\n"
    "+++ ${header} (generated)\n"
    "\n-inline constexpr int n = 99;\n"
    "\n+${original}\n")
  string(FIND "${output}" "${expected}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "idapbc diff output lacks \"${expected}\":\n${output}")
  endif()
endforeach()
if(NOT output MATCHES "\n@@ -[0-9]+,[0-9]+ \\+[0-9]+,[0-9]+ @@")
  message(FATAL_ERROR "idapbc diff output has no hunk header:\n${output}")
endif()

# A missing file is a difference against /dev/null.
file(WRITE ${header} "${text}")
file(REMOVE ${WORK_DIR}/check_report.txt)
diff_of(${WORK_DIR} 1)
foreach(expected "--- /dev/null\n" "+++ ${WORK_DIR}/check_report.txt (generated)\n")
  string(FIND "${output}" "${expected}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "idapbc diff output lacks \"${expected}\":\n${output}")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
