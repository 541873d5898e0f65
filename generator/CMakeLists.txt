# The symbolic core, one static library per pipeline stage so that each stage
# builds and tests on its own:
#   spec  -> load and validate a system spec (TOML + GiNaC parser)
#   zero  -> decide whether an expression is zero (symbolic, then numeric)
#   model -> symbolic model, matching PDEs and J2, derived control laws
#   check -> every verification of a spec, and its report (text, JSON, LaTeX)
#   emit  -> expression printer, CSE, template rendering, atomic file writing
#   codegen -> what a system's generated files contain (functions, metadata)
# idapbc_core bundles them for the command line and the tests.

function(idapbc_stage name)
  cmake_parse_arguments(S "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(idapbc_${name} STATIC ${sources})
  target_include_directories(idapbc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(idapbc_${name} PUBLIC PkgConfig::GINAC ${S_DEPS}
                        PRIVATE idapbc_warnings)
  set_target_properties(idapbc_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  idapbc_unity(idapbc_${name})
endfunction()

idapbc_stage(spec DEPS tomlplusplus::tomlplusplus fmt::fmt Eigen3::Eigen)
# The hardware settings of a scenario obey the simulation's own rules
# (runtime/hardware_rules.hpp, header-only, standard C++ only).
target_include_directories(idapbc_spec PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
idapbc_stage(zero DEPS Eigen3::Eigen fmt::fmt)
idapbc_stage(emit DEPS fmt::fmt)
idapbc_stage(model DEPS idapbc_spec idapbc_zero Eigen3::Eigen fmt::fmt)
idapbc_stage(check DEPS idapbc_model idapbc_emit nlohmann_json::nlohmann_json fmt::fmt)
idapbc_stage(codegen DEPS idapbc_check idapbc_emit fmt::fmt)

# templates/*.mustache are compiled into the code generator.
file(GLOB template_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.mustache)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE_DIR=${PROJECT_SOURCE_DIR}/templates -DOUTPUT=${embedded}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  DEPENDS ${template_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  COMMENT "Embedding templates/")
target_sources(idapbc_codegen PRIVATE ${embedded})

target_compile_definitions(idapbc_spec PUBLIC IDAPBC_VERSION="${PROJECT_VERSION}")

add_library(idapbc_core INTERFACE)
target_link_libraries(idapbc_core INTERFACE idapbc_spec idapbc_zero idapbc_model idapbc_check idapbc_emit idapbc_codegen)
