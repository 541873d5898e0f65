# One Catch2 executable per unit under test (tests/test_<unit>.cpp), plus
# end-to-end tests that drive the `idapbc` command line.
find_package(Catch2 2 REQUIRED)

add_library(idapbc_catch_main STATIC catch_main.cpp)
target_link_libraries(idapbc_catch_main PUBLIC Catch2::Catch2)

# Paths the tests need, known at configure time.
set(IDAPBC_TEST_DEFS
  IDAPBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IDAPBC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  IDAPBC_BINARY_DIR="${PROJECT_BINARY_DIR}")

function(idapbc_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    return()
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE idapbc_catch_main idapbc_warnings ${T_LIBS})
  target_compile_definitions(${name} PRIVATE ${IDAPBC_TEST_DEFS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

idapbc_test(test_diagnostics LIBS idapbc_spec)
idapbc_test(test_spec_loader LIBS idapbc_spec)
idapbc_test(test_zero LIBS idapbc_zero)
idapbc_test(test_printer LIBS idapbc_emit)
idapbc_test(test_cse LIBS idapbc_emit)
idapbc_test(test_model LIBS idapbc_model)
idapbc_test(test_check LIBS idapbc_model)
