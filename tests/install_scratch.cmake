# ctest fixture: installs this build into a fresh scratch prefix, as a user's
# `cmake --install build --prefix P` would, for tests/downstream.cmake and
# tests/install_relocatable.cmake.
#   cmake -DBUILD_DIR=<build> -DPREFIX=<scratch prefix> [-DMAN_PAGE=share/man/man1/idapbc.1]
#         -P install_scratch.cmake
foreach(var BUILD_DIR PREFIX)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_scratch.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()
include(GNUInstallDirs)
foreach(file ${CMAKE_INSTALL_BINDIR}/idapbc ${CMAKE_INSTALL_INCLUDEDIR}/idapbc/system_abi.h
             ${CMAKE_INSTALL_DATADIR}/idapbc/systems/ball_and_beam.toml
             ${CMAKE_INSTALL_DATADIR}/doc/idapbc/LICENSE
             ${CMAKE_INSTALL_DATADIR}/doc/idapbc/docs/mathematics.md
             ${MAN_PAGE})
  if(NOT EXISTS ${PREFIX}/${file})
    message(FATAL_ERROR "install_scratch: ${PREFIX}/${file} was not installed")
  endif()
endforeach()
file(GLOB_RECURSE config ${PREFIX}/*/idapbcConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "install_scratch: no idapbcConfig.cmake under ${PREFIX}")
endif()
