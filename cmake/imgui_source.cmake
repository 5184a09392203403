# Dear ImGui 1.86's own sources for the browser build, fetched at configure time, never committed.
# Debian's libimgui-dev ships only the headers, a native libimgui.a and the backends; the core .cpp
# files come from the Debian source package imgui=1.86+ds-1 through `apt-get source --download-only`,
# with a deb-src list made from the system's own /etc/apt/sources.list.d/*.sources (Types: deb ->
# deb-src) and apt state, cache and lists private to the build folder (the system's are untouched).
# The orig tarball is checked against a pinned SHA-256 and extracted into <build>/imgui-source.
# Defines the static library skewlab_imgui_web: the core, misc/cpp/imgui_stdlib and the GLFW backend
# (emscripten's built-in GLFW), with include folders laid out as Debian's (imgui.h, backends/,
# imgui_stdlib.h). It does NOT build the OpenGL3 backend (app/render/imgui_gl3_backend.cpp does) and
# is used only under the Emscripten toolchain.
set(SKEWLAB_IMGUI_SOURCE_VERSION "1.86+ds-1")
set(SKEWLAB_IMGUI_ORIG_TARBALL "imgui_1.86+ds.orig.tar.xz")
set(SKEWLAB_IMGUI_ORIG_SHA256 "0dace0e8e57d298eb6e93af12dc19420cb96330832f6495c733b90aeeef11f64")

set(work ${CMAKE_BINARY_DIR}/imgui-source)
set(SKEWLAB_IMGUI_ROOT ${work}/imgui-1.86)
set(tarball ${work}/${SKEWLAB_IMGUI_ORIG_TARBALL})

function(skewlab_fetch_imgui_tarball)
  file(GLOB system_sources /etc/apt/sources.list.d/*.sources)
  if(NOT system_sources)
    message(FATAL_ERROR "Dear ImGui source: no /etc/apt/sources.list.d/*.sources to derive a deb-src list from")
  endif()
  set(apt ${work}/apt)
  file(REMOVE_RECURSE ${apt})
  file(MAKE_DIRECTORY ${apt}/state/lists/partial ${apt}/cache/archives/partial)
  set(list_text "")
  foreach(source IN LISTS system_sources)
    file(READ ${source} text)
    string(REGEX REPLACE "(^|\n)Types:[ \t]*deb[ \t]*(\n|$)" "\\1Types: deb-src\\2" text "${text}")
    string(APPEND list_text "${text}\n")
  endforeach()
  file(WRITE ${apt}/deb-src.sources "${list_text}")
  set(options -o Dir::State=${apt}/state -o Dir::Cache=${apt}/cache
              -o Dir::Etc::SourceList=${apt}/deb-src.sources -o Dir::Etc::SourceParts=-)
  # --error-on=any: a source that cannot be reached fails here, not later as "no deb-src URIs".
  execute_process(COMMAND apt-get ${options} --error-on=any update
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(rc EQUAL 0)
    execute_process(COMMAND apt-get ${options} source --download-only imgui=${SKEWLAB_IMGUI_SOURCE_VERSION}
                    WORKING_DIRECTORY ${work} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  endif()
  if(NOT rc EQUAL 0 OR NOT EXISTS ${tarball})
    string(REGEX MATCH "(E|W|Err):[^\n]*" first_line "${err}")
    message(FATAL_ERROR "Dear ImGui source: cannot download imgui=${SKEWLAB_IMGUI_SOURCE_VERSION} with apt-get source "
                        "(the Debian source archive is unreachable or lacks it: ${first_line})")
  endif()
endfunction()

if(NOT EXISTS ${SKEWLAB_IMGUI_ROOT}/imgui.cpp)
  file(MAKE_DIRECTORY ${work})
  if(NOT EXISTS ${tarball})
    message(STATUS "Dear ImGui source: apt-get source imgui=${SKEWLAB_IMGUI_SOURCE_VERSION} into ${work}")
    skewlab_fetch_imgui_tarball()
  endif()
  file(SHA256 ${tarball} actual)
  if(NOT actual STREQUAL SKEWLAB_IMGUI_ORIG_SHA256)
    file(REMOVE ${tarball})
    message(FATAL_ERROR "Dear ImGui source: ${SKEWLAB_IMGUI_ORIG_TARBALL} has SHA-256 ${actual}, "
                        "not the pinned ${SKEWLAB_IMGUI_ORIG_SHA256}: refusing to build it (file removed)")
  endif()
  file(ARCHIVE_EXTRACT INPUT ${tarball} DESTINATION ${work})
  if(NOT EXISTS ${SKEWLAB_IMGUI_ROOT}/imgui.cpp)
    message(FATAL_ERROR "Dear ImGui source: ${SKEWLAB_IMGUI_ORIG_TARBALL} has no imgui-1.86/imgui.cpp")
  endif()
endif()

# The include layout of Debian's /usr/include/imgui: imgui.h and imgui_stdlib.h side by side, the
# backends under backends/.
set(include_dir ${work}/include)
file(MAKE_DIRECTORY ${include_dir})
foreach(header imconfig.h imgui.h imgui_internal.h imstb_rectpack.h imstb_textedit.h imstb_truetype.h misc/cpp/imgui_stdlib.h)
  get_filename_component(name ${header} NAME)
  file(CREATE_LINK ${SKEWLAB_IMGUI_ROOT}/${header} ${include_dir}/${name} SYMBOLIC)
endforeach()
file(CREATE_LINK ${SKEWLAB_IMGUI_ROOT}/backends ${include_dir}/backends SYMBOLIC)
set(SKEWLAB_IMGUI_BACKENDS_DIR ${SKEWLAB_IMGUI_ROOT}/backends)

add_library(skewlab_imgui_web STATIC
  ${SKEWLAB_IMGUI_ROOT}/imgui.cpp
  ${SKEWLAB_IMGUI_ROOT}/imgui_draw.cpp
  ${SKEWLAB_IMGUI_ROOT}/imgui_tables.cpp
  ${SKEWLAB_IMGUI_ROOT}/imgui_widgets.cpp
  ${SKEWLAB_IMGUI_ROOT}/misc/cpp/imgui_stdlib.cpp
  ${SKEWLAB_IMGUI_ROOT}/backends/imgui_impl_glfw.cpp)
target_include_directories(skewlab_imgui_web SYSTEM PUBLIC ${include_dir})
target_compile_options(skewlab_imgui_web PRIVATE -w)  # third-party source: not our warnings
target_link_options(skewlab_imgui_web INTERFACE -sUSE_GLFW=3)
