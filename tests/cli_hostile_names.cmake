# End to end through the command line: specs with hostile names are rejected
# by `idapbc generate` with one clear file:line:col error, exit 2, and nothing
# is written. Each case is the reference spec with one string replaced.
#   cmake -DIDAPBC_EXECUTABLE=... -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P cli_hostile_names.cmake
foreach(var IDAPBC_EXECUTABLE SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cli_hostile_names.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(READ ${SOURCE_DIR}/systems/ball_and_beam.toml reference)

# A previous output that a rejected spec must leave alone.
set(previous ${WORK_DIR}/previous)
file(WRITE ${previous}/ball_and_beam_controller.hpp "previous output\n")

set(failures "")
# hostile(<case> <find> <replace> <expected error after "file:line:col: error: ">)
function(hostile case find replace expected)
  string(FIND "${reference}" "${find}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "case ${case}: the reference spec has no '${find}' to replace")
  endif()
  string(SUBSTRING "${reference}" 0 ${at} head)
  string(LENGTH "${find}" find_length)
  math(EXPR rest "${at} + ${find_length}")
  string(SUBSTRING "${reference}" ${rest} -1 tail)
  set(spec ${WORK_DIR}/${case}.toml)
  file(WRITE ${spec} "${head}${replace}${tail}")

  foreach(out_dir ${WORK_DIR}/out_${case} ${previous})
    execute_process(COMMAND ${IDAPBC_EXECUTABLE} generate ${spec} -o ${out_dir}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    set(problem "")
    if(NOT rc EQUAL 2)
      set(problem "exit ${rc}, expected 2")
    elseif(NOT out STREQUAL "")
      set(problem "printed to stdout: ${out}")
    elseif(NOT err MATCHES "^${spec}:[0-9]+:[0-9]+: error: ([^\n]*)\n")
      set(problem "the first line of stderr is not 'file:line:col: error: ...'")
    elseif(NOT CMAKE_MATCH_1 STREQUAL expected)
      set(problem "error '${CMAKE_MATCH_1}', expected '${expected}'")
    endif()
    if(out_dir STREQUAL previous)
      file(GLOB left RELATIVE ${previous} ${previous}/* ${previous}/.*)
      file(READ ${previous}/ball_and_beam_controller.hpp kept)
      if(NOT left STREQUAL "ball_and_beam_controller.hpp" OR NOT kept STREQUAL "previous output\n")
        set(problem "${problem} the previous output was changed (now: ${left})")
      endif()
    elseif(EXISTS ${out_dir})
      set(problem "${problem} ${out_dir} was created")
    endif()
    if(problem)
      set(failures "${failures}\n${case}: ${problem}\n  stderr: ${err}" PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

hostile(semicolon_parameter "name = \"L\"" "name = \"L;\""
        "invalid name 'L;' for a parameter: a name must match [A-Za-z][A-Za-z0-9_]*")
hostile(comment_end_coordinate "name = \"q1\"" "name = \"q1*/\""
        "invalid name 'q1*/' for a coordinate: a name must match [A-Za-z][A-Za-z0-9_]*")
hostile(newline_coordinate "name = \"q2\"" "name = \"q\\n2\""
        "invalid name 'q\\n2' for a coordinate: a name must match [A-Za-z][A-Za-z0-9_]*")
hostile(newline_momentum "momenta = [\"p1\", \"p2\"]" "momenta = [\"p1\", \"p\\n2\"]"
        "invalid name 'p\\n2' for a momentum: a name must match [A-Za-z][A-Za-z0-9_]*")
hostile(keyword_system "name = \"ball_and_beam\"" "name = \"class\""
        "invalid name 'class' for the system: 'class' is a C/C++ keyword")
hostile(semicolon_system "name = \"ball_and_beam\"" "name = \"ball;beam\""
        "invalid name 'ball;beam' for the system: a name must match [A-Za-z][A-Za-z0-9_]*")
hostile(keyword_uncertain "parameters = [\"beta1\"" "parameters = [\"while\""
        "invalid name 'while' for an uncertain parameter: 'while' is a C/C++ keyword")
hostile(reserved_gamma "name = \"g\"" "name = \"gamma\""
        "invalid name 'gamma' for a parameter: 'gamma' is reserved for the generated code")
hostile(comment_end_label "label = \"beam length\"" "label = \"beam */ length\""
        "'label' must not contain '*/' (it would end a C++ comment)")

if(failures)
  message(FATAL_ERROR "hostile specs not rejected as expected:${failures}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
