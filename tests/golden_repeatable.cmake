# Determinism: `idapbc generate` run RUNS times (separate processes) on the
# shipped spec systems/<SYSTEM>.toml writes byte-identical files, C++ and C
# (TARGETS, default "cpp c"). The golden tests compare one run with the committed
# files; this catches output that changes from run to run (such as the
# rounding noise of a numeric certificate) even before it is committed.
# SPEC overrides the spec (a file that is not shipped). Each run gets an
# environment of a different size, which moves the stack and the heap as
# address randomization does, so output that depends on addresses shows, and
# a different IDAPBC_TEST_SYMBOL_SHIFT (generator/cli/main.cpp), which
# changes GiNaC's order of terms as other load addresses of the libraries
# do: output that follows that order shows in a few runs instead of
# hundreds. Shifts 0, 18, 36, ...: at 18 the cart-pole Jacobian of the first
# shared-reciprocal pass printed differently (as it did in about one run of
# ten, by address randomization, in golden_cart_pole_repeatable).
#   cmake -DIDAPBC_EXECUTABLE=... -DSOURCE_DIR=<repo> -DSYSTEM=<s> -DWORK_DIR=<scratch>
#         [-DSPEC=<file>] [-DRUNS=2] [-DTARGETS=cpp;c] -P golden_repeatable.cmake
foreach(var IDAPBC_EXECUTABLE SOURCE_DIR SYSTEM WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "golden_repeatable.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT RUNS)
  set(RUNS 2)
endif()
if(NOT TARGETS)
  set(TARGETS cpp c)
endif()
file(REMOVE_RECURSE ${WORK_DIR})
if(SPEC)
  set(spec ${SPEC})
else()
  set(spec ${SOURCE_DIR}/systems/${SYSTEM}.toml)
endif()
set(system ${SYSTEM})
foreach(target IN LISTS TARGETS)
  set(first "")
  foreach(run RANGE 1 ${RUNS})
    set(dir ${WORK_DIR}/${system}_${target}_${run})
    string(REPEAT "x" ${run}${run}${run} padding)
    math(EXPR shift "(${run} - 1) * 18")
    execute_process(COMMAND ${CMAKE_COMMAND} -E env IDAPBC_TEST_PADDING=${padding}
                            IDAPBC_TEST_SYMBOL_SHIFT=${shift}
                            ${IDAPBC_EXECUTABLE} generate ${spec} -o ${dir} --target ${target}
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "idapbc generate ${spec} --target ${target}: exit ${rc}\n${err}")
    endif()
    file(GLOB files RELATIVE ${dir} ${dir}/*)
    if(run EQUAL 1)
      set(first ${dir})
      set(first_files "${files}")
      continue()
    endif()
    if(NOT files STREQUAL first_files)
      message(FATAL_ERROR "${system} (${target}): run ${run} wrote ${files}, run 1 ${first_files}")
    endif()
    foreach(file IN LISTS files)
      file(SHA256 ${first}/${file} a)
      file(SHA256 ${dir}/${file} b)
      if(NOT a STREQUAL b)
        message(FATAL_ERROR "${system} (${target}): ${file} differs between run 1 and run ${run}; "
                            "compare ${first}/${file} and ${dir}/${file}")
      endif()
    endforeach()
  endforeach()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
