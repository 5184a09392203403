# skewlab_bench: decomposition speed/accuracy beside glm::decompose and Eigen, and hierarchy-update
# throughput. Google Benchmark and Eigen are needed here only (never by core or the app).
# It is deliberately NOT registered with CTest: timings on a shared machine are not pass/fail.
find_package(benchmark CONFIG QUIET)
find_package(Eigen3 3.3 CONFIG QUIET)

set(_skewlab_bench_default OFF)
if(benchmark_FOUND AND Eigen3_FOUND AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  set(_skewlab_bench_default ON)
endif()
option(SKEWLAB_BUILD_BENCH "Build tests/bench/skewlab_bench (needs Google Benchmark and Eigen3; default ON in Release when both are found)"
       ${_skewlab_bench_default})

if(NOT SKEWLAB_BUILD_BENCH)
  message(STATUS "skewlab_bench: skipped (SKEWLAB_BUILD_BENCH=OFF; benchmark found: ${benchmark_FOUND}, Eigen3 found: ${Eigen3_FOUND}, build type: ${CMAKE_BUILD_TYPE})")
  return()
endif()
if(NOT benchmark_FOUND OR NOT Eigen3_FOUND)
  message(STATUS "skewlab_bench: skipped, SKEWLAB_BUILD_BENCH=ON but benchmark found: ${benchmark_FOUND}, Eigen3 found: ${Eigen3_FOUND}")
  return()
endif()

add_executable(skewlab_bench bench_main.cpp)
target_link_libraries(skewlab_bench PRIVATE skewlab::core benchmark::benchmark Eigen3::Eigen)
skewlab_warnings(skewlab_bench)
