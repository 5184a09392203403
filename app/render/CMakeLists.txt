# skewlab_render: OpenGL 3.3 core drawing of a scene plus the Dear ImGui text overlay.
# Layer: above core and app/text (its captions' strings); below headless and gui.
# No GLFW, no OSMesa here: every GL entry point comes through gl_loader's get-proc table.
if(EMSCRIPTEN)
  # The browser: Dear ImGui built from its Debian source package (cmake/imgui_source.cmake), the
  # OpenGL3 backend compiled for WebGL2 (IMGUI_IMPL_OPENGL_ES3, emscripten's GLES3 headers).
  include(${PROJECT_SOURCE_DIR}/cmake/imgui_source.cmake)
  add_library(skewlab_imgui_opengl3 OBJECT imgui_gl3_backend.cpp)
  target_compile_definitions(skewlab_imgui_opengl3 PRIVATE
    SKEWLAB_IMGUI_OPENGL3_BACKEND_SOURCE="${SKEWLAB_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp")
  target_include_directories(skewlab_imgui_opengl3 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(skewlab_imgui_opengl3 PRIVATE skewlab_imgui_web)
  target_compile_options(skewlab_imgui_opengl3 PRIVATE -w)  # third-party source: not our warnings
  set(SKEWLAB_IMGUI_LIBRARY skewlab_imgui_web)
  set(SKEWLAB_IMGUI_BACKENDS_INCLUDE ${SKEWLAB_IMGUI_BACKENDS_DIR})
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

  # Dear ImGui's OpenGL3 backend ships as source in libimgui-dev's examples. The prebuilt copy in
  # libimgui.a dlopens libGL, which breaks under OSMesa, so we compile our own with a custom loader.
  find_file(SKEWLAB_IMGUI_OPENGL3_BACKEND imgui_impl_opengl3.cpp
    PATHS /usr/share/doc/libimgui-dev/examples/backends
    NO_DEFAULT_PATH)
  find_path(SKEWLAB_IMGUI_BACKENDS_INCLUDE imgui_impl_opengl3_loader.h
    PATHS /usr/include/imgui/backends ${IMGUI_INCLUDE_DIRS}
    PATH_SUFFIXES backends)
  if(NOT SKEWLAB_IMGUI_OPENGL3_BACKEND OR NOT SKEWLAB_IMGUI_BACKENDS_INCLUDE)
    message(FATAL_ERROR
      "Dear ImGui's OpenGL3 backend source (imgui_impl_opengl3.cpp) or its loader header was not found. "
      "It is shipped in /usr/share/doc/libimgui-dev/examples/backends/ by the Debian package libimgui-dev. "
      "Minimal images often strip /usr/share/doc: remove the dpkg 'path-exclude=/usr/share/doc/*' rule "
      "(e.g. /etc/dpkg/dpkg.cfg.d/excludes) and run 'apt-get install --reinstall libimgui-dev', "
      "or pass -DSKEWLAB_IMGUI_OPENGL3_BACKEND=/path/to/imgui_impl_opengl3.cpp.")
  endif()

  # The backend as an OBJECT library whose objects are put on the final link line of every
  # executable using skewlab_render (see target_link_libraries below), ahead of libimgui.a, so the
  # archive's libGL-dlopening copy is never pulled in.
  add_library(skewlab_imgui_opengl3 OBJECT imgui_gl3_backend.cpp)
  target_compile_definitions(skewlab_imgui_opengl3 PRIVATE
    SKEWLAB_IMGUI_OPENGL3_BACKEND_SOURCE="${SKEWLAB_IMGUI_OPENGL3_BACKEND}")
  target_include_directories(skewlab_imgui_opengl3 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_include_directories(skewlab_imgui_opengl3 SYSTEM PRIVATE ${SKEWLAB_IMGUI_BACKENDS_INCLUDE})
  target_link_libraries(skewlab_imgui_opengl3 PRIVATE PkgConfig::IMGUI)
  target_compile_options(skewlab_imgui_opengl3 PRIVATE -w)  # third-party source: not our warnings
  # ImGui 1.86's gl3w union declares ptr[53] beside a 54-pointer struct, and load_procs fills 54 slots
  # through ptr[]: the last write stays inside the union but is out of ptr's bounds, which UBSan
  # (preset asan) reports. The storage is valid, so bounds checking is off for this one third-party file.
  target_compile_options(skewlab_imgui_opengl3 PRIVATE -fno-sanitize=bounds)
  set_target_properties(skewlab_imgui_opengl3 PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(SKEWLAB_IMGUI_LIBRARY PkgConfig::IMGUI)
endif()

# Shaders: shaders/*.vert|frag -> one generated .cpp of raw strings, rebuilt when a shader changes.
set(SKEWLAB_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
file(GLOB SKEWLAB_SHADER_FILES CONFIGURE_DEPENDS ${SKEWLAB_SHADER_DIR}/*.vert ${SKEWLAB_SHADER_DIR}/*.frag)
set(SKEWLAB_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${SKEWLAB_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${SKEWLAB_SHADER_DIR} -DOUTPUT=${SKEWLAB_EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SKEWLAB_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

# What a frame shows, as data (frame_desc.hpp, describe_scene, the factor-chain caption): no GL, no
# ImGui, so the lesson models (app/lessons) build on it below every host.
add_library(skewlab_render_model STATIC describe_scene.cpp factor_chain_caption.cpp)
target_include_directories(skewlab_render_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(skewlab_render_model PUBLIC skewlab::core skewlab_text glm::glm)
set_target_properties(skewlab_render_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
skewlab_warnings(skewlab_render_model)

add_library(skewlab_render STATIC
  camera.cpp
  gl_loader.cpp
  imgui_layer.cpp
  offscreen_target.cpp
  renderer.cpp
  stroke_geometry.cpp
  text_layout.cpp
  ${SKEWLAB_EMBEDDED_SHADERS})
target_include_directories(skewlab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(skewlab_render SYSTEM PRIVATE ${SKEWLAB_IMGUI_BACKENDS_INCLUDE})
target_link_libraries(skewlab_render
  PUBLIC skewlab_render_model skewlab::core skewlab_text glm::glm ${SKEWLAB_IMGUI_LIBRARY}
  INTERFACE skewlab_imgui_opengl3 $<TARGET_OBJECTS:skewlab_imgui_opengl3>)
set_target_properties(skewlab_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
skewlab_warnings(skewlab_render)
