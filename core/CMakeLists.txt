# skewlab_core: transforms, the hierarchy, inheritance policies and decomposition: the bottom layer,
# standard library + GLM only. core/io/ (scene files, atomic writes) is the only place that does
# I/O; its scene_file.cpp is the only user of nlohmann_json (a private dependency).

file(GLOB_RECURSE SKEWLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE SKEWLAB_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
# io/gltf is its own library (skewlab_gltf, below): it links tinygltf, which core does not.
list(FILTER SKEWLAB_CORE_SOURCES EXCLUDE REGEX "/io/gltf/")
list(FILTER SKEWLAB_CORE_HEADERS EXCLUDE REGEX "/io/gltf/")
# Public headers are every .hpp outside a detail/ folder. A detail/ folder holds internals (today
# core/decompose/detail/: tolerances, the shared predicates, matrix helpers, QR, the rank-deficient
# polar path, the SIMD kernels' lane block): core's sources and the white-box tests use them through
# the build tree, but they are not installed (nor is any .inl, which is not a .hpp).
# tests/install checks that the installed headers include only installed headers, that none of
# these is installed, and that no installed path has a detail/ folder.
set(SKEWLAB_CORE_INTERNAL_HEADERS ${SKEWLAB_CORE_HEADERS})
list(FILTER SKEWLAB_CORE_INTERNAL_HEADERS INCLUDE REGEX "/detail/")
list(FILTER SKEWLAB_CORE_HEADERS EXCLUDE REGEX "/detail/")
list(TRANSFORM SKEWLAB_CORE_INTERNAL_HEADERS REPLACE "^${CMAKE_CURRENT_SOURCE_DIR}/" "")
if(NOT SKEWLAB_CORE_INTERNAL_HEADERS)
  message(FATAL_ERROR "core/CMakeLists.txt found no internal header under a detail/ folder")
endif()

add_library(skewlab_core STATIC ${SKEWLAB_CORE_SOURCES})
add_library(skewlab::core ALIAS skewlab_core)
target_sources(skewlab_core PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR} FILES ${SKEWLAB_CORE_HEADERS})
target_link_libraries(skewlab_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(skewlab_core PUBLIC cxx_std_20)
set_target_properties(skewlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
set_property(TARGET skewlab_core PROPERTY SKEWLAB_INTERNAL_HEADERS ${SKEWLAB_CORE_INTERNAL_HEADERS})
skewlab_warnings(skewlab_core)

# Consumers write #include <skewlab/scene.hpp>: in the build tree through a link to this folder,
# once installed through include/skewlab/.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/include/skewlab SYMBOLIC)
target_include_directories(skewlab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# glTF 2.0 files through tinygltf (Debian libtinygltf-dev, a shared library): the native build only.
if(NOT EMSCRIPTEN)
  add_subdirectory(io/gltf)
endif()
