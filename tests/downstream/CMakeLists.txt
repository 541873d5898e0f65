# A downstream project, as a user would write one: it finds the installed
# idapbc package, generates the ball and beam controller at build time with
# idapbc_generate() (C++ and C99 targets) and links a small program against
# each. tests/downstream.cmake copies it out of the source tree, configures,
# builds and runs it from ctest.
cmake_minimum_required(VERSION 3.25)
project(idapbc_downstream LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)

find_package(idapbc 0.1 CONFIG REQUIRED)

# The shipped spec, from the package (a project of your own names its own).
idapbc_generate(TARGET bb_cpp SPEC ${idapbc_SYSTEMS_DIR}/ball_and_beam.toml LANGUAGE cpp)
idapbc_generate(TARGET bb_c SPEC ${idapbc_SYSTEMS_DIR}/ball_and_beam.toml LANGUAGE c)

# The generated code must build cleanly under a user's strict warnings.
add_executable(controller_cpp main.cpp)
target_compile_options(controller_cpp PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(controller_cpp PRIVATE bb_cpp)

add_executable(controller_c main.c)
target_compile_options(controller_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(controller_c PRIVATE bb_c)
