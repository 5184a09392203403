# The lesson models (lesson.hpp): state, evaluation through core, views as render::FrameDesc data.
# Below every host: core, the text catalogue and render's frame description only (no GL, no ImGui).
add_library(skewlab_lessons STATIC
  factor_chain.cpp
  polar.cpp
  registry.cpp
  scene.cpp
  snuggle.cpp
  story.cpp
  workspace.cpp)
target_include_directories(skewlab_lessons PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(skewlab_lessons PUBLIC skewlab::core skewlab_text skewlab_render_model)
skewlab_warnings(skewlab_lessons)
