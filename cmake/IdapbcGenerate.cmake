# idapbc_generate(TARGET <name> SPEC <spec.toml> [LANGUAGE cpp|c] [OUTPUT_DIR <dir>])
#
# Generates a controller from a system spec at build time, as protobuf_generate
# does for .proto files, and defines library <name> over it:
#   LANGUAGE cpp (default): an INTERFACE library with the header-only
#     <system>_controller.hpp and <system>_plant.hpp (needs Eigen3::Eigen).
#   LANGUAGE c: a STATIC library compiled from <system>_controller.c.
# The spec is verified first; a design that does not verify fails the build.
# The `idapbc` program is the in-tree target when there is one, else the
# imported idapbc::idapbc of find_package(idapbc CONFIG), else the
# IDAPBC_EXECUTABLE variable (include() of this file from a checkout).
function(idapbc_generate)
  cmake_parse_arguments(G "" "TARGET;SPEC;LANGUAGE;OUTPUT_DIR" "" ${ARGN})
  if(NOT G_TARGET OR NOT G_SPEC)
    message(FATAL_ERROR "idapbc_generate: TARGET and SPEC are required")
  endif()
  if(NOT G_LANGUAGE)
    set(G_LANGUAGE cpp)
  endif()
  get_filename_component(spec ${G_SPEC} ABSOLUTE)
  if(NOT EXISTS ${spec})
    message(FATAL_ERROR "idapbc_generate: no spec at ${spec}")
  endif()
  # The system's name (and so the file names) is the spec's top-level `name`.
  file(STRINGS ${spec} name_line REGEX "^name[ \t]*=[ \t]*\"[A-Za-z][A-Za-z0-9_]*\"" LIMIT_COUNT 1)
  if(NOT name_line)
    message(FATAL_ERROR "idapbc_generate: ${spec} has no top-level name = \"...\" line")
  endif()
  string(REGEX REPLACE "^name[ \t]*=[ \t]*\"([A-Za-z0-9_]+)\".*" "\\1" system "${name_line}")
  if(NOT G_OUTPUT_DIR)
    set(G_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/idapbc/${G_TARGET})
  endif()
  if(TARGET idapbc)
    set(exe $<TARGET_FILE:idapbc>)
    set(exe_dep idapbc)
  elseif(TARGET idapbc::idapbc)
    set(exe $<TARGET_FILE:idapbc::idapbc>)
    set(exe_dep $<TARGET_FILE:idapbc::idapbc>)
  elseif(IDAPBC_EXECUTABLE)
    set(exe ${IDAPBC_EXECUTABLE})
    set(exe_dep ${IDAPBC_EXECUTABLE})
  else()
    message(FATAL_ERROR "idapbc_generate: no idapbc program: find_package(idapbc CONFIG) or set "
                        "IDAPBC_EXECUTABLE")
  endif()

  if(G_LANGUAGE STREQUAL "cpp")
    set(outputs ${G_OUTPUT_DIR}/${system}_controller.hpp ${G_OUTPUT_DIR}/${system}_plant.hpp
                ${G_OUTPUT_DIR}/${system}_jacobian.hpp ${G_OUTPUT_DIR}/${system}_system.cpp)
  elseif(G_LANGUAGE STREQUAL "c")
    set(outputs ${G_OUTPUT_DIR}/${system}_controller.h ${G_OUTPUT_DIR}/${system}_controller.c)
  else()
    message(FATAL_ERROR "idapbc_generate: LANGUAGE must be cpp or c, got ${G_LANGUAGE}")
  endif()
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${exe} generate ${spec} -o ${G_OUTPUT_DIR} --target ${G_LANGUAGE}
    DEPENDS ${spec} ${exe_dep}
    COMMENT "idapbc: generating ${system} (${G_LANGUAGE}) from ${G_SPEC}"
    VERBATIM)
  add_custom_target(${G_TARGET}_sources DEPENDS ${outputs})

  if(G_LANGUAGE STREQUAL "cpp")
    add_library(${G_TARGET} INTERFACE)
    target_include_directories(${G_TARGET} INTERFACE ${G_OUTPUT_DIR})
    if(NOT TARGET Eigen3::Eigen)  # the generated headers include <Eigen/Core>
      find_package(Eigen3 3.3 REQUIRED NO_MODULE)
    endif()
    target_link_libraries(${G_TARGET} INTERFACE Eigen3::Eigen)
  else()
    add_library(${G_TARGET} STATIC ${G_OUTPUT_DIR}/${system}_controller.c)
    target_include_directories(${G_TARGET} PUBLIC ${G_OUTPUT_DIR})
    find_library(IDAPBC_LIBM m)
    if(IDAPBC_LIBM)
      target_link_libraries(${G_TARGET} PUBLIC ${IDAPBC_LIBM})
    endif()
  endif()
  add_dependencies(${G_TARGET} ${G_TARGET}_sources)
endfunction()
