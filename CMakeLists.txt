cmake_minimum_required(VERSION 3.25)
project(skewlab VERSION 0.1.0 DESCRIPTION "Teaching visualizer for accumulated transforms" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Under emscripten the app is the browser build (app/web, preset web-app); off unless asked for.
if(EMSCRIPTEN)
  set(SKEWLAB_APP_DEFAULT OFF)
else()
  set(SKEWLAB_APP_DEFAULT ON)
endif()
option(SKEWLAB_BUILD_APP "Build the skewlab executable (CLI, headless renderer, GUI; under emscripten the browser app)"
       ${SKEWLAB_APP_DEFAULT})
option(SKEWLAB_BUILD_TESTS "Build the doctest suites and register them with CTest" ON)
option(SKEWLAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)

# Applies the project's warning set to one target.
function(skewlab_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 at -O2 reports std::string operator+ as overlapping memcpy (GCC bug 105329, a false
    # positive fixed in 13).
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(SKEWLAB_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(EMSCRIPTEN)
  # The browser builds: core and its tests compiled to WebAssembly, run under node (preset web);
  # the app as a page (preset web-app, app/web).
  include(cmake/web_system_headers.cmake)
else()
  find_package(glm CONFIG REQUIRED)
  find_package(nlohmann_json CONFIG REQUIRED)
endif()
include(GNUInstallDirs)

add_subdirectory(core)
if(SKEWLAB_BUILD_APP)
  add_subdirectory(app)
endif()
if(SKEWLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation: skewlab::core for other CMake projects via find_package(skewlab).
if(EMSCRIPTEN)
  return()
endif()
include(CMakePackageConfigHelpers)
install(TARGETS skewlab_core EXPORT skewlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skewlab)
install(EXPORT skewlabTargets NAMESPACE skewlab:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skewlab)
configure_package_config_file(cmake/skewlabConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/skewlabConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skewlab)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/skewlabConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skewlabConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/skewlabConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/skewlab)
if(SKEWLAB_BUILD_APP)
  install(TARGETS skewlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
