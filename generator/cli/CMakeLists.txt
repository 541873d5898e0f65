add_executable(idapbc main.cpp commands.cpp)
target_link_libraries(idapbc PRIVATE idapbc_core CLI11::CLI11 fmt::fmt idapbc_warnings)
set_target_properties(idapbc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
