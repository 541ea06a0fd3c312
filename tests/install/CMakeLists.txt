# install.consumers: cmake --install into a temporary prefix, then the examples built against it
# with find_package(hrt) and with pkg-config, and the exported symbols checked (install_test.sh).
# install.packages: the CPack packages (.deb, .tar.gz) unpacked and built against (package_test.sh).
set(reason "")
if(HRT_SANITIZE)
  # A sanitized libhrt needs its consumers built and run with the sanitizer runtime; what the
  # tests check (install layout, package files, linking) is the same as in the release pass.
  set(reason "HRT_SANITIZE=ON: the installed library is instrumented; the release pass runs this test")
endif()
add_test(NAME install.consumers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_INSTALL_LIBDIR} "${reason}")
set_tests_properties(install.consumers PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME install.packages
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/packages "${reason}")
set_tests_properties(install.packages PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
