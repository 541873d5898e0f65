# A downstream project, as a user would write one: it generates the ball and
# beam controller at build time with idapbc_generate() (C++ and C99 targets)
# and links a small program against each. tests/downstream.cmake configures,
# builds and runs it from ctest.
cmake_minimum_required(VERSION 3.25)
project(idapbc_downstream LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)

# Where idapbc keeps its CMake module and which spec to build; the idapbc
# program itself comes from IDAPBC_EXECUTABLE (there is no in-tree target here).
set(IDAPBC_CMAKE_DIR "" CACHE PATH "Directory holding IdapbcGenerate.cmake")
set(IDAPBC_SPEC "" CACHE FILEPATH "System spec to generate (name = \"ball_and_beam\")")
include(${IDAPBC_CMAKE_DIR}/IdapbcGenerate.cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

idapbc_generate(TARGET bb_cpp SPEC ${IDAPBC_SPEC} LANGUAGE cpp)
idapbc_generate(TARGET bb_c SPEC ${IDAPBC_SPEC} LANGUAGE c)

# The generated code must build cleanly under a user's strict warnings.
add_executable(controller_cpp main.cpp)
target_compile_options(controller_cpp PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(controller_cpp PRIVATE bb_cpp)

add_executable(controller_c main.c)
target_compile_options(controller_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(controller_c PRIVATE bb_c)
