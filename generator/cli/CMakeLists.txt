# The `idapbc` command line: one file per subcommand group, all in this folder.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(idapbc ${cli_sources})
target_include_directories(idapbc PRIVATE ${PROJECT_SOURCE_DIR}/generator)
target_link_libraries(idapbc PRIVATE idapbc_core idapbc_runtime idapbc_builtin_systems
                      CLI11::CLI11 fmt::fmt idapbc_warnings)
set_target_properties(idapbc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
idapbc_unity(idapbc)
