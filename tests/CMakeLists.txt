# Test suites, all registered with CTest. Each folder registers its own tests in its own
# CMakeLists.txt, and a test's CTest label is the name of that folder (ctest -L <folder>), checked
# by packages.test_labels_are_folders; this file registers none.
#   tests/core       : doctest unit and property tests of core/ (label core; under preset web the
#                      same suite as WebAssembly under node, label web, the build flavour)
#   tests/cli        : the skewlab executable driven as a user would
#   tests/text       : the catalogue, core's prose in Chinese, numbers
#   tests/gltf       : glTF files (core/io/gltf) and `skewlab inspect`
#   tests/lessons    : the lesson models and the story on the lessons library alone (no ImGui, no GL)
#   tests/render     : the renderer's and `skewlab render`'s goldens, animated output, the handout
#   tests/gui        : `skewlab app` driven by scripts, headless and under Xvfb, its full-UI goldens
#   tests/install    : find_package(skewlab) from a consumer
#   tests/packages   : every system file used comes from the package list; the labels are the folders
#   tests/fuzz       : libFuzzer targets, one CTest test running them all (SKEWLAB_FUZZ=ON, clang)
#   tests/bench      : benchmarks, no CTest test
#   tests/support    : shared helpers (RNG, norms, processes, the golden-image comparator)
#   tests/sanitizers : the LeakSanitizer suppressions scripts/test.sh's asan stage uses
if(EMSCRIPTEN)
  include(${SKEWLAB_DOCTEST_MODULE})
else()
  find_package(doctest CONFIG REQUIRED)
  include(doctest)
  # Debian's python3 (in scripts/common.sh's list), not whichever a PATH puts first: a test must not
  # pass only on a machine with a hand-installed interpreter.
  find_program(SKEWLAB_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
endif()

# doctest's runner, compiled once (tests/support/doctest_main.cpp) and linked by every doctest
# executable instead of each test file carrying its own copy of the framework's implementation.
add_library(skewlab_doctest_main STATIC support/doctest_main.cpp)
target_link_libraries(skewlab_doctest_main PUBLIC doctest::doctest)
target_compile_features(skewlab_doctest_main PUBLIC cxx_std_20)
skewlab_warnings(skewlab_doctest_main)
if(EMSCRIPTEN)
  # node's stdout counts as a terminal: no colour codes in the test list that discovery parses.
  target_compile_definitions(skewlab_doctest_main PRIVATE DOCTEST_CONFIG_COLORS_NONE)
endif()

add_subdirectory(core)
if(EMSCRIPTEN)
  return()  # preset web: core's suite only
endif()

# Benchmarks (tests/bench): built in Release when Google Benchmark and Eigen3 are found; never a CTest
# test. Added before the suites below, with gui first among them, so that the build's two largest
# translation units (bench_main.cpp, scenario_tests.cpp) start early instead of finishing alone.
add_subdirectory(bench)

if(SKEWLAB_BUILD_APP)
  add_subdirectory(gui)
  add_subdirectory(cli)
  add_subdirectory(text)
  add_subdirectory(lessons)
  add_subdirectory(gltf)
  add_subdirectory(render)

  # Re-bless every golden in screenshots/ from this build: cmake --build <dir> --target bless-goldens.
  # The renderer's and `skewlab render`'s (tests/render, the cases named "golden*") and the full
  # UI's (tests/gui, the cases named "render.*").
  add_custom_target(bless-goldens
    COMMAND ${CMAKE_COMMAND} -E env SKEWLAB_BLESS=1 $<TARGET_FILE:skewlab_render_tests> "--test-case=golden*"
    COMMAND ${CMAKE_COMMAND} -E env SKEWLAB_BLESS=1 $<TARGET_FILE:skewlab_gui_scenario_tests> "--test-case=render.*"
    COMMENT "Re-blessing the goldens in screenshots/"
    VERBATIM)
  add_dependencies(bless-goldens skewlab_render_tests skewlab_gui_scenario_tests)
endif()

add_subdirectory(install)
add_subdirectory(packages)

# libFuzzer targets (tests/fuzz): clang only, off by default; see tests/fuzz/CMakeLists.txt.
option(SKEWLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang and libclang-rt)" OFF)
if(SKEWLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
