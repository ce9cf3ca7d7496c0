# The installed runtime and its packages (cmake/TarnInstall.cmake, cmake/TarnPackage.cmake).

# cmake --install into a temporary prefix; examples/embed-scheduler and a tarn::world consumer
# built and run against that prefix alone.
add_test(NAME install.embed_scheduler_builds_against_the_prefix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/embed_scheduler.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR})
set_tests_properties(install.embed_scheduler_builds_against_the_prefix PROPERTIES TIMEOUT 600)

# cpack -G DEB, the packages inspected with dpkg-deb and tarn-viewer run from one extracted.
add_test(NAME install.deb_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(install.deb_package PROPERTIES TIMEOUT 600)
