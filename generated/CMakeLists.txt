# Shipped systems: every generated/<system>/<system>_system.cpp is compiled
# into the runtime, with a registry so `idapbc simulate` finds them by name.
file(GLOB system_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_system.cpp)
list(SORT system_sources)
set(declarations "")
set(entries "")
foreach(source IN LISTS system_sources)
  get_filename_component(file ${source} NAME_WE)
  string(REGEX REPLACE "_system$" "" name ${file})
  string(APPEND declarations "extern \"C\" const idapbc_system* idapbc_system_${name}(void);\n")
  string(APPEND entries "      idapbc_system_${name},\n")
endforeach()
configure_file(builtin_systems.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_systems.cpp @ONLY)

add_library(idapbc_builtin_systems STATIC ${system_sources}
            ${CMAKE_CURRENT_BINARY_DIR}/builtin_systems.cpp)
target_include_directories(idapbc_builtin_systems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/runtime)
foreach(source IN LISTS system_sources)
  get_filename_component(dir ${source} DIRECTORY)
  target_include_directories(idapbc_builtin_systems PRIVATE ${dir})
endforeach()
target_link_libraries(idapbc_builtin_systems PUBLIC Eigen3::Eigen
                      PRIVATE idapbc_warnings)
