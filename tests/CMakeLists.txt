# Test suites, all registered with CTest.
#   skewlab_core_tests : doctest unit and property tests of core/   (label: core)
#   tests/cli          : the skewlab executable driven as a user would (label: cli)
#   tests/text         : the catalogue, core's prose in Chinese, numbers (label: text)
#   tests/render       : golden-image tests of the renderer          (label: render)
#   tests/gui          : `skewlab app` driven by scripts, its golden  (labels: gui, render)
#   tests/install      : find_package(skewlab) from a consumer        (label: install)
#   tests/packages     : every system file used comes from the package list (label: packages)
#   tests/support      : shared helpers (RNG, norms, processes, the golden-image comparator)
if(EMSCRIPTEN)
  include(${SKEWLAB_DOCTEST_MODULE})
else()
  find_package(doctest CONFIG REQUIRED)
  include(doctest)
  # Debian's python3 (in scripts/common.sh's list), not whichever a PATH puts first: a test must not
  # pass only on a machine with a hand-installed interpreter.
  find_program(SKEWLAB_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
endif()

file(GLOB SKEWLAB_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(skewlab_core_tests ${SKEWLAB_CORE_TEST_SOURCES})
target_link_libraries(skewlab_core_tests PRIVATE skewlab::core doctest::doctest)
target_include_directories(skewlab_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
skewlab_warnings(skewlab_core_tests)
if(EMSCRIPTEN)
  # The same suite as WebAssembly under node (CMAKE_CROSSCOMPILING_EMULATOR, preset web): the data
  # files it reads through node's own file system (NODERAWFS), a heap that grows.
  target_link_options(skewlab_core_tests PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sTOTAL_STACK=1048576
                      -sEXIT_RUNTIME=1)
  # node's stdout counts as a terminal: no colour codes in the test list that discovery parses.
  target_compile_definitions(skewlab_core_tests PRIVATE DOCTEST_CONFIG_COLORS_NONE)
  doctest_discover_tests(skewlab_core_tests TEST_PREFIX "wasm: " PROPERTIES LABELS web)
  return()
endif()
doctest_discover_tests(skewlab_core_tests PROPERTIES LABELS core)

if(SKEWLAB_BUILD_APP)
  add_subdirectory(cli)
  add_subdirectory(text)
  add_subdirectory(render)
  add_subdirectory(gui)
endif()

# skewlab::core is usable from another CMake project after `cmake --install`, and installs only
# its public headers (core/CMakeLists.txt: everything outside a detail/ folder).
get_target_property(SKEWLAB_INTERNAL_HEADERS skewlab_core SKEWLAB_INTERNAL_HEADERS)
string(REPLACE ";" "|" SKEWLAB_INTERNAL_HEADERS "${SKEWLAB_INTERNAL_HEADERS}")
add_test(NAME "install: find_package(skewlab) from a consumer project"
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 "-DINTERNAL_HEADERS=${SKEWLAB_INTERNAL_HEADERS}"
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties("install: find_package(skewlab) from a consumer project" PROPERTIES LABELS install)

add_subdirectory(packages)

# Benchmarks (tests/bench): built in Release when Google Benchmark and Eigen3 are found; never a CTest test.
add_subdirectory(bench)

# libFuzzer targets (tests/fuzz): clang only, off by default; see tests/fuzz/CMakeLists.txt.
option(SKEWLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang and libclang-rt)" OFF)
if(SKEWLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
