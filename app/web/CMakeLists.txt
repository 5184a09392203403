# The browser build (preset web-app, ./scripts/web.sh): `skewlab app` compiled to WebAssembly with
# WebGL2 through emscripten's built-in GLFW, the gui library's frames driven by
# emscripten_set_main_loop (web_host.cpp). Two pages from the same objects:
#   skewlab.html        one self-contained file (-sSINGLE_FILE=1) that opens from file://
#   site/index.html     with index.js, index.wasm and index.data beside it, for a static web host
# The fonts are the system's Debian fonts cut by subset_fonts.py and embedded at their system paths.
# It does NOT link app/headless or app/encode (OSMesa, FFmpeg, giflib, std::thread).
find_program(SKEWLAB_WEB_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
execute_process(COMMAND ${SKEWLAB_WEB_PYTHON} -c "import fontTools" RESULT_VARIABLE fonttools_missing
                OUTPUT_QUIET ERROR_QUIET)
if(fonttools_missing)
  message(FATAL_ERROR "the browser build cuts its fonts with fontTools: install the Debian package python3-fonttools")
endif()

set(SKEWLAB_WEB_FONTS ${CMAKE_CURRENT_BINARY_DIR}/fonts)
set(SKEWLAB_WEB_FONTS_STAMP ${CMAKE_CURRENT_BINARY_DIR}/fonts.stamp)
file(GLOB SKEWLAB_CATALOGUE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/text/*.def)
add_custom_command(
  OUTPUT ${SKEWLAB_WEB_FONTS_STAMP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SKEWLAB_WEB_FONTS}
  COMMAND ${SKEWLAB_WEB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/subset_fonts.py ${PROJECT_SOURCE_DIR}
          ${SKEWLAB_WEB_FONTS} ${SKEWLAB_WEB_FONTS_STAMP}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/subset_fonts.py ${PROJECT_SOURCE_DIR}/app/render/imgui_layer.hpp
          ${PROJECT_SOURCE_DIR}/app/render/imgui_layer.cpp ${SKEWLAB_CATALOGUE_FILES}
  COMMENT "Cutting the embedded fonts (fontTools)"
  VERBATIM)
add_custom_target(skewlab_web_fonts DEPENDS ${SKEWLAB_WEB_FONTS_STAMP})

add_library(skewlab_web_host OBJECT web_main.cpp web_host.cpp)
target_link_libraries(skewlab_web_host PUBLIC skewlab_gui skewlab_cli)
skewlab_warnings(skewlab_web_host)

set(SKEWLAB_WEB_LINK_OPTIONS
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1 -sMINIFY_HTML=0
  --shell-file ${CMAKE_CURRENT_SOURCE_DIR}/shell.html)

function(skewlab_web_page target output_name output_dir)
  add_executable(${target})
  target_link_libraries(${target} PRIVATE skewlab_web_host)
  target_link_options(${target} PRIVATE ${SKEWLAB_WEB_LINK_OPTIONS} ${ARGN})
  set_target_properties(${target} PROPERTIES SUFFIX ".html" OUTPUT_NAME ${output_name}
    RUNTIME_OUTPUT_DIRECTORY ${output_dir}
    LINK_DEPENDS "${SKEWLAB_WEB_FONTS_STAMP};${CMAKE_CURRENT_SOURCE_DIR}/shell.html")
  add_dependencies(${target} skewlab_web_fonts)
endfunction()

# One file: the fonts inside the wasm (--embed-file), the wasm inside the page (base64).
skewlab_web_page(skewlab skewlab ${CMAKE_BINARY_DIR} -sSINGLE_FILE=1
                 "SHELL:--embed-file ${SKEWLAB_WEB_FONTS}@/usr/share/fonts")
# A site: the fonts in index.data, fetched beside index.wasm (needs http://, not file://).
skewlab_web_page(skewlab_site index ${CMAKE_BINARY_DIR}/site
                 "SHELL:--preload-file ${SKEWLAB_WEB_FONTS}@/usr/share/fonts")
