# skewlab_core_tests (label core): doctest unit and property tests of core/, every .cpp here.
# Under emscripten (preset web) the same suite is WebAssembly run under node, labelled web instead:
# web names the build flavour, not a folder, so that `ctest -L web` in build/web is the whole stage.
file(GLOB SKEWLAB_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(skewlab_core_tests ${SKEWLAB_CORE_TEST_SOURCES})
target_link_libraries(skewlab_core_tests PRIVATE skewlab::core skewlab_doctest_main)
target_include_directories(skewlab_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
skewlab_warnings(skewlab_core_tests)
if(EMSCRIPTEN)
  # CMAKE_CROSSCOMPILING_EMULATOR (preset web) runs it under node: the data files it reads through
  # node's own file system (NODERAWFS), a heap that grows.
  target_link_options(skewlab_core_tests PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sTOTAL_STACK=1048576
                      -sEXIT_RUNTIME=1)
  doctest_discover_tests(skewlab_core_tests TEST_PREFIX "wasm: " PROPERTIES LABELS web)
else()
  doctest_discover_tests(skewlab_core_tests PROPERTIES LABELS core)
endif()
