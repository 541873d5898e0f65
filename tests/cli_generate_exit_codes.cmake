# `idapbc generate` exit codes, end to end: 0 and the written files for a good
# spec; 1 when a check fails (the report on stderr, nothing written); 2 for
# bad input (nothing written). `idapbc diff` answers 1 for a failed check too.
#   cmake -DIDAPBC_EXECUTABLE=... -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P cli_generate_exit_codes.cmake
foreach(var IDAPBC_EXECUTABLE SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cli_generate_exit_codes.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(reference ${SOURCE_DIR}/systems/ball_and_beam.toml)

# run(<expected exit code> <args>...): sets `out` and `err` in the caller.
macro(run expected)
  execute_process(COMMAND ${IDAPBC_EXECUTABLE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${expected}")
    message(FATAL_ERROR "idapbc ${ARGN}: exit ${rc}, expected ${expected}\nstdout: ${out}\nstderr: ${err}")
  endif()
endmacro()
function(require_absent dir why)
  if(EXISTS ${dir})
    message(FATAL_ERROR "${why}: ${dir} was created")
  endif()
endfunction()

# A good spec: exit 0, the five C++ files, their paths on stdout.
run(0 generate ${reference} -o ${WORK_DIR}/good)
foreach(file ball_and_beam_controller.hpp ball_and_beam_plant.hpp ball_and_beam_jacobian.hpp
             ball_and_beam_system.cpp check_report.txt)
  if(NOT EXISTS ${WORK_DIR}/good/${file} OR NOT out MATCHES "${WORK_DIR}/good/${file}\n")
    message(FATAL_ERROR "generate did not write or list ${file}:\n${out}")
  endif()
endforeach()

# A design whose potential matching PDE fails: V_d without the 1/sqrt(2) of
# paper eq. (39).
file(READ ${reference} text)
string(REPLACE "asinh(q1/L)/sqrt(2))^2" "asinh(q1/L))^2" broken "${text}")
if(broken STREQUAL text)
  message(FATAL_ERROR "the reference spec's V_d changed; update this test")
endif()
set(failing ${WORK_DIR}/failing.toml)
file(WRITE ${failing} "${broken}")
run(1 check ${failing})
run(1 generate ${failing} -o ${WORK_DIR}/failing_out)
require_absent(${WORK_DIR}/failing_out "generate of a failing design")
if(NOT err MATCHES "FAIL +potential matching PDE" OR
   NOT err MATCHES "\n${failing}: error: the design does not verify; nothing was generated\n$")
  message(FATAL_ERROR "generate of a failing design: no report and no error line on stderr:\n${err}")
endif()
if(NOT out STREQUAL "")
  message(FATAL_ERROR "generate of a failing design printed to stdout:\n${out}")
endif()
run(1 generate ${failing} -o ${WORK_DIR}/failing_out --target c)
require_absent(${WORK_DIR}/failing_out "generate --target c of a failing design")
# An existing output is left as it was.
run(1 generate ${failing} -o ${WORK_DIR}/good)
file(READ ${WORK_DIR}/good/ball_and_beam_controller.hpp kept)
file(READ ${SOURCE_DIR}/generated/ball_and_beam/ball_and_beam_controller.hpp committed)
if(NOT kept STREQUAL committed)
  message(FATAL_ERROR "generate of a failing design changed the previous output")
endif()
run(1 diff ${failing} ${WORK_DIR}/good)

# Bad input: a TOML syntax error, a missing file, an unknown target.
run(2 generate ${SOURCE_DIR}/tests/data/bad/syntax_error.toml -o ${WORK_DIR}/bad_out)
require_absent(${WORK_DIR}/bad_out "generate of a spec with a syntax error")
if(NOT err MATCHES "syntax_error.toml:[0-9]+:[0-9]+: error: ")
  message(FATAL_ERROR "generate of a spec with a syntax error: no file:line:col error:\n${err}")
endif()
run(2 generate ${WORK_DIR}/no_such_spec.toml -o ${WORK_DIR}/bad_out)
require_absent(${WORK_DIR}/bad_out "generate of a missing spec")
run(2 generate ${reference} -o ${WORK_DIR}/bad_out --target fortran)
require_absent(${WORK_DIR}/bad_out "generate --target fortran")
file(REMOVE_RECURSE ${WORK_DIR})
