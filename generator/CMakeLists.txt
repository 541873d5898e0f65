# The symbolic core, one static library per pipeline stage so that each stage
# builds and tests on its own:
#   spec  -> load and validate a system spec (TOML + GiNaC parser)
#   zero  -> decide whether an expression is zero (symbolic, then numeric)
#   model -> symbolic model, design, matching PDEs, adaptive audit, check report
#   emit  -> expression printer, CSE, template rendering, atomic file writing
#   codegen -> what a system's generated files contain (functions, metadata)
# idapbc_core bundles them for the command line and the tests.

function(idapbc_stage name)
  cmake_parse_arguments(S "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)  # a stage still being written: headers only
    add_library(idapbc_${name} INTERFACE)
    target_include_directories(idapbc_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(idapbc_${name} INTERFACE PkgConfig::GINAC ${S_DEPS})
    return()
  endif()
  add_library(idapbc_${name} STATIC ${sources})
  target_include_directories(idapbc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(idapbc_${name} PUBLIC PkgConfig::GINAC ${S_DEPS}
                        PRIVATE idapbc_warnings)
  set_target_properties(idapbc_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

idapbc_stage(spec DEPS tomlplusplus::tomlplusplus fmt::fmt)
idapbc_stage(zero DEPS Eigen3::Eigen fmt::fmt)
idapbc_stage(emit DEPS fmt::fmt)
idapbc_stage(model DEPS idapbc_spec idapbc_zero Eigen3::Eigen fmt::fmt)
target_compile_definitions(idapbc_spec PUBLIC IDAPBC_VERSION="${PROJECT_VERSION}")

add_library(idapbc_core INTERFACE)
target_link_libraries(idapbc_core INTERFACE idapbc_spec idapbc_zero idapbc_model idapbc_emit)
