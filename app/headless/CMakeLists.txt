# skewlab_headless: offscreen rendering with OSMesa (the only OSMesa user), PNG output, animations
# through skewlab_encode, the lesson handout page.
# Layer: above render and encode; skewlab_render_command (`skewlab render`) also uses cli. Below gui.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)

add_library(skewlab_headless STATIC
  demo_scenes.cpp
  frame_languages.cpp
  animation_writer.cpp
  headless_renderer.cpp
  osmesa_context.cpp
  handout.cpp
  png_writer.cpp)
target_include_directories(skewlab_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# stb's implementations live in libstb (brought in through imgui's pkg-config "Requires: stb").
# OSMesa's header only: libOSMesa is opened at the first context (osmesa_context.cpp), not linked.
target_include_directories(skewlab_headless SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(skewlab_headless PUBLIC skewlab_render skewlab_encode PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
skewlab_warnings(skewlab_headless)

add_executable(skewlab_render_demo render_demo.cpp)
target_link_libraries(skewlab_render_demo PRIVATE skewlab_headless skewlab_cli)
skewlab_warnings(skewlab_render_demo)

add_executable(skewlab_render_bench render_bench.cpp)
target_link_libraries(skewlab_render_bench PRIVATE skewlab_headless)
skewlab_warnings(skewlab_render_bench)

# `skewlab render`: command-line front of the headless renderer.
add_library(skewlab_render_command STATIC render_command.cpp)
target_link_libraries(skewlab_render_command PUBLIC skewlab_headless skewlab_lessons skewlab_cli)
skewlab_warnings(skewlab_render_command)
