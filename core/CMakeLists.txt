# skewlab_core: transforms, hierarchy policies and decomposition. Standard library + GLM only;
# the scene-file unit (scene_file.*) is the one place that does I/O and uses nlohmann_json.

file(GLOB_RECURSE SKEWLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE SKEWLAB_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)

add_library(skewlab_core STATIC ${SKEWLAB_CORE_SOURCES})
add_library(skewlab::core ALIAS skewlab_core)
target_sources(skewlab_core PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR} FILES ${SKEWLAB_CORE_HEADERS})
target_link_libraries(skewlab_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(skewlab_core PUBLIC cxx_std_20)
set_target_properties(skewlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
skewlab_warnings(skewlab_core)

# Consumers write #include <skewlab/scene.hpp>: in the build tree through a link to this folder,
# once installed through include/skewlab/.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/include/skewlab SYMBOLIC)
target_include_directories(skewlab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
