# skewlab_gui: the interactive app (`skewlab app`): Dear ImGui panels over the renderer, in a GLFW
# window or, with --frames, in the headless OSMesa path (app/headless). No GL calls of its own:
# drawing goes through skewlab_render, the GL context through GLFW or skewlab_headless.
# Under emscripten the same library without its hosts and the OSMesa path: app/web supplies
# runWindowed (emscripten_set_main_loop over window_frame.cpp) and the browser's runHeadless.
set(SKEWLAB_GUI_SOURCES
  app_command.cpp
  app_settings.cpp
  app_state.cpp
  frame_language.cpp
  frame_loop.cpp
  help_overlay.cpp
  hierarchy_panel.cpp
  ini_path.cpp
  input_script.cpp
  inspector_panel.cpp
  lesson_tabs.cpp
  lessons/lesson_factor_chain.cpp
  lessons/lesson_polar.cpp
  lessons/lesson_scene.cpp
  lessons/lesson_snuggle.cpp
  lessons/lesson_story.cpp
  lessons/panels.cpp
  menu_bar.cpp
  policy_panel.cpp
  presenter.cpp
  shortcuts.cpp
  state_dump.cpp
  unsaved_changes.cpp
  widgets.cpp
  window_frame.cpp)

if(EMSCRIPTEN)
  add_library(skewlab_gui STATIC ${SKEWLAB_GUI_SOURCES})
  target_include_directories(skewlab_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  # GLFW is emscripten's built-in JS library (-sUSE_GLFW=3, brought by skewlab_imgui_web).
  target_link_libraries(skewlab_gui
    PUBLIC skewlab_lessons skewlab_render skewlab::core
    PRIVATE skewlab_cli nlohmann_json::nlohmann_json)
  skewlab_warnings(skewlab_gui)
  return()
endif()

find_package(glfw3 CONFIG REQUIRED)

add_library(skewlab_gui STATIC
  ${SKEWLAB_GUI_SOURCES}
  headless_app.cpp
  story_frames.cpp
  window_app.cpp)
target_include_directories(skewlab_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Layer: the top library, above headless, render and cli (args, scene selection), which
# app/CMakeLists.txt defines before this folder. skewlab_headless brings skewlab_render and the
# project's own ImGui OpenGL3 backend.
target_link_libraries(skewlab_gui
  PUBLIC skewlab_lessons skewlab_headless skewlab_render skewlab::core
  PRIVATE skewlab_cli glfw nlohmann_json::nlohmann_json)
skewlab_warnings(skewlab_gui)

# A stand-alone `skewlab app` for development and the GUI tests, besides the skewlab executable's
# `app` subcommand (the same runAppCommand): skewlab_gui_dev ARGS == skewlab app ARGS.
add_executable(skewlab_gui_dev dev_main.cpp)
target_link_libraries(skewlab_gui_dev PRIVATE skewlab_gui skewlab_cli)
skewlab_warnings(skewlab_gui_dev)
