# The skewlab executable: CLI subcommands, the headless renderer and (later) the GUI.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/headless/CMakeLists.txt)
  add_subdirectory(headless)
endif()

file(GLOB SKEWLAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(skewlab_cli STATIC ${SKEWLAB_CLI_SOURCES})
target_include_directories(skewlab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skewlab_cli PUBLIC skewlab::core nlohmann_json::nlohmann_json)
target_compile_definitions(skewlab_cli PRIVATE SKEWLAB_VERSION="${PROJECT_VERSION}")
skewlab_warnings(skewlab_cli)

add_executable(skewlab main.cpp)
target_link_libraries(skewlab PRIVATE skewlab_cli)
skewlab_warnings(skewlab)
