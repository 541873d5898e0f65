# `mpirun -n 2 idapbc sweep ...` writes the same files as one process, byte
# for byte, whether that process runs on one thread or two: rank 0 gathers
# the rows of both ranks and writes them in run-index order; and so do two
# shards of two ranks each, merged.
#   cmake -DIDAPBC_EXECUTABLE=... -DMPIEXEC=... -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P cli_sweep_mpi.cmake
foreach(var IDAPBC_EXECUTABLE MPIEXEC SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cli_sweep_mpi.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

set(plan ${SOURCE_DIR}/systems/ball_and_beam.toml --scenario case2 --set t_end=5
    --axis q0[1]=grid:-1:1:3 --axis q0[2]=grid:-1.5:1.5:5 --controllers paper,matched,standard
    --no-plot)
function(sweep name)
  execute_process(COMMAND ${ARGN} ${IDAPBC_EXECUTABLE} sweep ${plan} --out ${WORK_DIR}/${name}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "sweep ${name} exited ${status}:\n${out}\n${err}")
  endif()
endfunction()

sweep(threads1)
sweep(threads2)
# CI runs as root, which mpirun refuses unless told; two ranks on two cores
# (or fewer) need --oversubscribe.
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
# In the sanitizer build (scripts/sanitize.sh), the ranks run without leak
# checks: Open MPI does not free what its components allocate (MPI_Finalize
# unloads them), and those stacks end in an unloaded module, which no
# suppression can name. The one-process runs above keep their leak checks.
# (A build without ASan ignores the variable.)
if(DEFINED ENV{ASAN_OPTIONS} AND NOT "$ENV{ASAN_OPTIONS}" STREQUAL "")
  set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:detect_leaks=0")
else()
  set(ENV{ASAN_OPTIONS} "detect_leaks=0")
endif()
sweep(mpi2 ${MPIEXEC} -n 2 --oversubscribe)

foreach(run threads2 mpi2)
  foreach(file runs.csv summary.json sweep.json)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/threads1/${file}
                            ${WORK_DIR}/${run}/${file} RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "${run}/${file} differs from the one-thread sweep's")
    endif()
  endforeach()
endforeach()
file(STRINGS ${WORK_DIR}/mpi2/runs.csv rows)
list(LENGTH rows count)
if(NOT count EQUAL 46)
  message(FATAL_ERROR "mpi2/runs.csv has ${count} lines, expected 1 + 45")
endif()

# Shards run by two ranks each: rank r of shard K of N takes the runs whose
# hash modulo N R is K + N r, exactly its share of shard K's runs, so the
# merged shards equal the one-process sweep (with K R + r, the old split,
# the ranks of shard 0 of 2 computed runs of shard 1 and missed their own).
foreach(k 0 1)
  execute_process(COMMAND ${MPIEXEC} -n 2 --oversubscribe ${IDAPBC_EXECUTABLE} sweep ${plan}
                          --out ${WORK_DIR}/shards --shard ${k}/2 --threads 1
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "shard ${k}/2 on 2 ranks exited ${status}:\n${out}\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${IDAPBC_EXECUTABLE} sweep merge ${WORK_DIR}/shards --no-plot
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "merging the shards of 2 ranks exited ${status}:\n${out}\n${err}")
endif()
foreach(file runs.csv summary.json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/threads1/${file}
                          ${WORK_DIR}/shards/${file} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "shards/${file} (2 shards of 2 ranks) differs from the one-thread sweep's")
  endif()
endforeach()
message(STATUS "mpirun -n 2, one thread, two threads and shards of 2 ranks: the same files")
