# CPack: `cpack` in a configured, built tree makes hrt-<version>-Linux.tar.gz and
# hrt_<version>_<arch>.deb of what `cmake --install` installs (docs/packaging.md). One package
# holds everything (libraries, headers, CMake package, pkg-config files, the CLI).
set(CPACK_PACKAGE_NAME hrt)
set(CPACK_PACKAGE_VENDOR "hrt")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Runtime for Toon Boom Harmony game exports")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "hrt maintainers")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR TGZ DEB)
set(CPACK_SOURCE_GENERATOR "")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION libs)
# Package dependencies from the shared objects and programs (libzip, pugixml, polyclipping, libstdc++).
find_program(HRT_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(HRT_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
endif()
include(CPack)
