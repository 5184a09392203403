# The install test (label install): skewlab::core is usable from another CMake project after
# `cmake --install`, and installs only its public headers (core/CMakeLists.txt: everything outside a
# detail/ folder). check_install.cmake installs the build into a scratch prefix and builds consumer/
# against it with the flags of the build under test.
get_target_property(SKEWLAB_INTERNAL_HEADERS skewlab_core SKEWLAB_INTERNAL_HEADERS)
string(REPLACE ";" "|" SKEWLAB_INTERNAL_HEADERS "${SKEWLAB_INTERNAL_HEADERS}")
add_test(NAME "install: find_package(skewlab) from a consumer project"
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 "-DINTERNAL_HEADERS=${SKEWLAB_INTERNAL_HEADERS}"
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties("install: find_package(skewlab) from a consumer project" PROPERTIES LABELS install)
