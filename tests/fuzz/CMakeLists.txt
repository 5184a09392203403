# libFuzzer targets (issue 7): built only with -DSKEWLAB_FUZZ=ON and clang. Two presets turn it on:
# asan (everything, as scripts/test.sh builds it; its CTest suite includes the fuzz test below) and
# fuzz (only these three targets, for long exploratory runs):
#   cmake --preset fuzz && cmake --build --preset fuzz      (the build preset builds the three targets)
#   tests/fuzz/run_fuzzers.sh 30 build/fuzz/tests/fuzz
# The code under test (core, and the CLI's parsing units) needs coverage instrumentation
# (-fsanitize=fuzzer-no-link) so that the fuzzer sees its branches, and ASan + UBSan. Needs
# libclang-rt-14-dev (libFuzzer runtime).
#   * preset asan, where the whole build is already under ASan + UBSan: skewlab_core and skewlab_cli
#     themselves get the instrumentation and the targets link them, so core is compiled once. The
#     other executables that link them carry the (inert) coverage hooks too; the sanitizers' runtime
#     defines them.
#   * preset fuzz (no app, no global sanitizer flags): core and the four parsing units are compiled a
#     second time here, with the instrumentation and the sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SKEWLAB_FUZZ=ON needs clang (libFuzzer is part of clang's runtime), but the C++ compiler is "
                      "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}. Use the preset: cmake --preset fuzz "
                      "(Debian: apt-get install clang libclang-rt-14-dev).")
endif()

set(SKEWLAB_FUZZ_SANITIZERS address,undefined)
set(SKEWLAB_FUZZ_COMPILE_FLAGS -fsanitize=fuzzer-no-link,${SKEWLAB_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                               -fno-omit-frame-pointer)

if(TARGET skewlab_cli AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address" AND CMAKE_CXX_FLAGS MATCHES
                                                                              "-fsanitize=[^ ]*undefined")
  foreach(code skewlab_core skewlab_cli skewlab_gltf)
    target_compile_options(${code} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_library(skewlab_fuzz_code INTERFACE)
  target_link_libraries(skewlab_fuzz_code INTERFACE skewlab_cli skewlab_gltf skewlab::core nlohmann_json::nlohmann_json)
  target_include_directories(skewlab_fuzz_code INTERFACE ${PROJECT_SOURCE_DIR}/core)
else()
  # Core (the decompose policy uses the batch kernel, so it is in too, and core/io/gltf with Debian's
  # tinygltf, which itself is not instrumented), plus the CLI's parsers.
  file(GLOB_RECURSE SKEWLAB_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
  find_package(CLI11 CONFIG REQUIRED)  # scene_options defines its flags on cli::Parser
  find_package(TinyGLTF CONFIG REQUIRED)
  add_library(skewlab_fuzz_code STATIC ${SKEWLAB_FUZZ_CORE_SOURCES}
              ${PROJECT_SOURCE_DIR}/app/cli/args.cpp
              ${PROJECT_SOURCE_DIR}/app/cli/matrix_text.cpp
              ${PROJECT_SOURCE_DIR}/app/cli/parser.cpp
              ${PROJECT_SOURCE_DIR}/app/cli/scene_options.cpp)
  target_include_directories(skewlab_fuzz_code PUBLIC ${CMAKE_BINARY_DIR}/include ${PROJECT_SOURCE_DIR}/core
                                                      ${PROJECT_SOURCE_DIR}/app)
  target_link_libraries(skewlab_fuzz_code PUBLIC glm::glm nlohmann_json::nlohmann_json CLI11::CLI11 TinyGLTF::TinyGLTF)
  target_compile_features(skewlab_fuzz_code PUBLIC cxx_std_20)
  target_compile_options(skewlab_fuzz_code PUBLIC ${SKEWLAB_FUZZ_COMPILE_FLAGS})
  target_link_options(skewlab_fuzz_code PUBLIC -fsanitize=${SKEWLAB_FUZZ_SANITIZERS})
  skewlab_warnings(skewlab_fuzz_code)
endif()

foreach(target skewlab_fuzz_matrix_text skewlab_fuzz_scene_json skewlab_fuzz_decompose)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE skewlab_fuzz_code)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  skewlab_warnings(${target})
endforeach()

# ctest -L fuzz: each target for SKEWLAB_FUZZ_SECONDS (default 30) on a scratch copy of its seed
# corpus, one CTest test per target, so that ctest -j runs them beside each other and the other tests.
set(SKEWLAB_FUZZ_SECONDS 30 CACHE STRING "Seconds per fuzz target for the CTest fuzz tests")
foreach(target skewlab_fuzz_matrix_text skewlab_fuzz_scene_json skewlab_fuzz_decompose)
  set(name "fuzz: ${target} for ${SKEWLAB_FUZZ_SECONDS} s")
  add_test(NAME "${name}" COMMAND ${CMAKE_COMMAND} -E env FUZZ_TARGETS=${target} FUZZ_JOBS=1
                                  ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh ${SKEWLAB_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR})
  # COST: with no timing history (a fresh clone) ctest -j starts the costliest tests first, so the
  # fuzzers' fixed SKEWLAB_FUZZ_SECONDS run beside the other tests instead of after them.
  # PROCESSORS 2 and one lock: under scripts/test.sh's ctest -j (cores + 1) a running fuzzer leaves
  # room for one other test only, and the fuzzers run one after another, so each has a core for its
  # whole SKEWLAB_FUZZ_SECONDS (libFuzzer's time limit is wall time: sharing a core would fuzz less).
  set_tests_properties("${name}" PROPERTIES LABELS fuzz TIMEOUT 3600 COST 100000 PROCESSORS 2 RESOURCE_LOCK skewlab_fuzz)
endforeach()
