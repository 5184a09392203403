# The skewlab executable. Layers, each using only core and the layers listed before it:
#   cli/      argument plumbing (the CLI11 parser layer), size parsing, exit codes; the core-only
#             subcommands (world, policies, decompose)                     -> skewlab_cli
#   text/     the catalogue of visible strings (standard library only)     -> skewlab_text
#   render/   OpenGL 3.3 drawing and the ImGui text overlay, no window system (uses text)
#                                                                          -> skewlab_render
#   encode/   pixels -> GIF (giflib) / MP4 (FFmpeg libraries); no GL     -> skewlab_encode
#   headless/ OSMesa contexts, PNG output, animations (uses render, encode); the `render` command (also cli)
#                                                                          -> skewlab_headless, skewlab_render_command
#   gui/      GLFW + Dear ImGui app, the `app` command (uses headless, render, cli) -> skewlab_gui
#   web/      the browser host (emscripten): the same gui library without headless/encode -> skewlab_web
# commands.cpp (the subcommand table) and main.cpp are the executable itself: commands.cpp is the
# composition root, the one file that sees every layer, so it lives here and in no library.
file(GLOB SKEWLAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(NOT TARGET skewlab_gltf)
  # The browser build has no glTF reader (tinygltf is native only, core/CMakeLists.txt), so no `inspect`.
  list(FILTER SKEWLAB_CLI_SOURCES EXCLUDE REGEX "/inspect_command\\.cpp$")
endif()
if(NOT EMSCRIPTEN)  # under emscripten: cmake/web_system_headers.cmake
  find_package(CLI11 CONFIG REQUIRED)  # header-only (libcli11-dev)
endif()
add_library(skewlab_cli STATIC ${SKEWLAB_CLI_SOURCES})
target_include_directories(skewlab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skewlab_cli PUBLIC skewlab::core nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11)
if(TARGET skewlab_gltf)
  target_link_libraries(skewlab_cli PUBLIC skewlab_gltf)
endif()
skewlab_warnings(skewlab_cli)

add_subdirectory(text)
add_subdirectory(render)
add_subdirectory(lessons)
if(EMSCRIPTEN)
  add_subdirectory(gui)
  add_subdirectory(web)
  return()
endif()
add_subdirectory(encode)
add_subdirectory(headless)
add_subdirectory(gui)

add_executable(skewlab main.cpp commands.cpp)
target_link_libraries(skewlab PRIVATE skewlab_cli skewlab_render_command skewlab_gui)
target_compile_definitions(skewlab PRIVATE SKEWLAB_VERSION="${PROJECT_VERSION}")
skewlab_warnings(skewlab)
