# What `cmake --install` puts under the prefix, and the Debian package
# (`cpack -G DEB`). The installed program finds its files relative to its
# own location (runtime/install_paths.hpp), so the prefix can be moved.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(IDAPBC_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/idapbc)
set(IDAPBC_INSTALL_SYSTEMSDIR ${CMAKE_INSTALL_DATADIR}/idapbc/systems)
set(IDAPBC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/idapbc)

install(TARGETS idapbc EXPORT idapbcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT idapbcTargets NAMESPACE idapbc:: DESTINATION ${IDAPBC_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/idapbcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/idapbcConfig.cmake
  INSTALL_DESTINATION ${IDAPBC_INSTALL_CMAKEDIR}
  PATH_VARS IDAPBC_INSTALL_INCLUDEDIR IDAPBC_INSTALL_SYSTEMSDIR)
# 0.x: a new minor version may change the spec format or the generated API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/idapbcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/idapbcConfig.cmake ${PROJECT_BINARY_DIR}/idapbcConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/IdapbcGenerate.cmake
        DESTINATION ${IDAPBC_INSTALL_CMAKEDIR})

# The shipped specs (their compiled systems are inside the program), the
# documentation and the license.
file(GLOB shipped_specs ${PROJECT_SOURCE_DIR}/systems/*.toml)
install(FILES ${shipped_specs} DESTINATION ${IDAPBC_INSTALL_SYSTEMSDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# idapbc.1, made from `idapbc --help` by help2man so that it cannot drift
# from the program (its footer carries EXIT STATUS, ENVIRONMENT and FILES).
find_program(IDAPBC_HELP2MAN help2man)
if(IDAPBC_HELP2MAN)
  set(man_page ${PROJECT_BINARY_DIR}/idapbc.1)
  add_custom_command(OUTPUT ${man_page}
    COMMAND ${IDAPBC_HELP2MAN} --no-info --section=1 --version-string=${PROJECT_VERSION}
            "--name=verified adaptive IDA-PBC controllers from a system spec"
            --output=${man_page} $<TARGET_FILE:idapbc>
    DEPENDS idapbc
    COMMENT "help2man: idapbc.1"
    VERBATIM)
  add_custom_target(idapbc_man ALL DEPENDS ${man_page})
  install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no idapbc.1 (scripts/install-deps.sh installs it)")
endif()

# Debian package. The program links GiNaC, CLN and fmt (dpkg-shlibdeps finds
# those); `simulate` compiles specs that are not shipped with g++ against
# Eigen, so both are dependencies too; gnuplot only draws the figures.
set(IDAPBC_PACKAGE_CONTACT "idapbc maintainers <maintainers@users.noreply.idapbc.example>"
    CACHE STRING "Maintainer of the Debian package")
set(CPACK_PACKAGE_NAME idapbc)
set(CPACK_PACKAGE_VENDOR "idapbc")
set(CPACK_PACKAGE_CONTACT "${IDAPBC_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "verified, generated, adaptive IDA-PBC controllers from a system spec")
set(CPACK_PACKAGE_DESCRIPTION
    "idapbc turns a TOML spec of an underactuated mechanical system into an IDA-PBC controller: it verifies the design with GiNaC (matching PDEs, equilibrium, stability, the adaptive law), generates C++17 and C99 code, and simulates the closed loop on the true plant.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "g++, libeigen3-dev (>= 3.3)")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox | gnuplot")
include(CPack)
