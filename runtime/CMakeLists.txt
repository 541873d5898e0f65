# The runtime: closed-loop simulation, metrics, CSV, summaries and plots on any
# system exposed through the `idapbc_system` table of system_abi.h. It knows
# nothing of GiNaC or the generator.
file(GLOB runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(idapbc_runtime STATIC ${runtime_sources})
target_include_directories(idapbc_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(idapbc_runtime
  PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json fmt::fmt ${CMAKE_DL_LIBS}
  PRIVATE idapbc_warnings SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
target_link_libraries(idapbc_runtime PRIVATE TBB::tbb)
idapbc_unity(idapbc_runtime)
if(MPI_C_FOUND)
  target_link_libraries(idapbc_runtime PRIVATE MPI::MPI_C)
  # The C interface only: the C++ bindings would need libmpi_cxx.
  set_source_files_properties(sweep_mpi.cpp PROPERTIES COMPILE_DEFINITIONS
                              "IDAPBC_HAVE_MPI;OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
endif()
set_target_properties(idapbc_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

# How to compile a user's generated system into a shared object at run time:
# the compiler and flags this project is built with (shared_object.cpp).
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
get_target_property(eigen_include_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET eigen_include_dirs 0 IDAPBC_EIGEN_INCLUDE_DIR)
set(IDAPBC_CXX_COMPILER "${CMAKE_CXX_COMPILER}")
# The flags as separate arguments (the compiler is run without a shell), each
# a C++ raw string literal of build_config.hpp.
separate_arguments(cxx_flags UNIX_COMMAND
  "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}} ${CMAKE_CXX17_STANDARD_COMPILE_OPTION}")
set(IDAPBC_CXX_FLAGS "")
foreach(flag IN LISTS cxx_flags)
  string(APPEND IDAPBC_CXX_FLAGS "R\"idapbc(${flag})idapbc\", ")
endforeach()
# system_abi.h: installed under include/idapbc and found relative to the
# executable (so the prefix can move), or from the source tree in a build.
include(GNUInstallDirs)
file(RELATIVE_PATH IDAPBC_INCLUDE_DIR_FROM_BINDIR "/prefix/${CMAKE_INSTALL_BINDIR}"
     "/prefix/${CMAKE_INSTALL_INCLUDEDIR}/idapbc")
set(IDAPBC_SOURCE_RUNTIME_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
configure_file(build_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/runtime_build_config.hpp @ONLY)

# What a user's generated system.cpp includes besides its own files.
install(FILES system_abi.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/idapbc)
