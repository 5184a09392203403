# Under the Emscripten toolchain (presets web, web-app): Debian's header-only glm, nlohmann-json,
# doctest and CLI11 as imported INTERFACE targets of the same names that their CMake configs define
# on a native build.
# Their configs are not found under the toolchain's find root, and /usr/include itself cannot be an
# include folder there (glibc's headers would shadow emscripten's libc), so each package's own
# folder is linked into <build>/web-system-include and only that folder is searched.
# It does NOT bring any compiled library: only header-only packages can be used this way.
set(SKEWLAB_WEB_SYSTEM_INCLUDE ${CMAKE_BINARY_DIR}/web-system-include)
file(MAKE_DIRECTORY ${SKEWLAB_WEB_SYSTEM_INCLUDE})
foreach(spec "glm::glm|glm|libglm-dev" "nlohmann_json::nlohmann_json|nlohmann|nlohmann-json3-dev"
             "doctest::doctest|doctest|doctest-dev" "CLI11::CLI11|CLI|libcli11-dev")
  string(REPLACE "|" ";" spec "${spec}")
  list(GET spec 0 target)
  list(GET spec 1 folder)
  list(GET spec 2 package)
  if(NOT IS_DIRECTORY /usr/include/${folder})
    message(FATAL_ERROR "/usr/include/${folder} not found: install the Debian package ${package}")
  endif()
  file(CREATE_LINK /usr/include/${folder} ${SKEWLAB_WEB_SYSTEM_INCLUDE}/${folder} SYMBOLIC)
  add_library(${target} INTERFACE IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${SKEWLAB_WEB_SYSTEM_INCLUDE})
endforeach()
# doctest's CMake module (doctest_discover_tests) is a plain script: include it from its place.
set(SKEWLAB_DOCTEST_MODULE /usr/lib/cmake/doctest/doctest.cmake)
