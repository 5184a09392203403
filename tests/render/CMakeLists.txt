# Render tests (label: render): golden images of the renderer and of `skewlab render` (the test
# cases named "golden: ..."; re-blessed by the bless-goldens target, tests/CMakeLists.txt), error
# paths, sequences, and byte-identical output across llvmpipe thread counts.
add_executable(skewlab_render_tests render_tests.cpp)
target_link_libraries(skewlab_render_tests PRIVATE skewlab_headless skewlab_doctest_main)
target_compile_definitions(skewlab_render_tests PRIVATE
  SKEWLAB_SCREENSHOTS_DIR="${PROJECT_SOURCE_DIR}/screenshots"
  SKEWLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  SKEWLAB_RENDER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SKEWLAB_EXE="$<TARGET_FILE:skewlab>")
add_dependencies(skewlab_render_tests skewlab)
skewlab_warnings(skewlab_render_tests)
doctest_discover_tests(skewlab_render_tests PROPERTIES LABELS render)

add_test(NAME render.same_across_llvmpipe_threads
  COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:skewlab_render_demo>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/lp-threads -P ${CMAKE_CURRENT_SOURCE_DIR}/same_across_threads.cmake)
set_tests_properties(render.same_across_llvmpipe_threads PROPERTIES LABELS render)

# The rules that keep the view's text readable (render/text_layout): no GL, no ImGui (the
# catalogue, app/text, gives the "(+N more)" line).
add_executable(skewlab_text_layout_test text_layout_test.cpp ${PROJECT_SOURCE_DIR}/app/render/text_layout.cpp)
target_include_directories(skewlab_text_layout_test PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(skewlab_text_layout_test PRIVATE skewlab_text skewlab_doctest_main)
skewlab_warnings(skewlab_text_layout_test)
doctest_discover_tests(skewlab_text_layout_test TEST_PREFIX "text_layout: " PROPERTIES LABELS render)

# The font atlas and the languages: CJK glyphs only when needed, a missing CJK font reported.
add_executable(skewlab_font_atlas_test font_atlas_test.cpp)
target_link_libraries(skewlab_font_atlas_test PRIVATE skewlab_headless skewlab_doctest_main)
skewlab_warnings(skewlab_font_atlas_test)
doctest_discover_tests(skewlab_font_atlas_test TEST_PREFIX "render: " PROPERTIES LABELS render)

# The view's words: the factor-chain caption builder and the catalogue phrases (no GL context).
add_executable(skewlab_caption_test caption_test.cpp)
target_link_libraries(skewlab_caption_test PRIVATE skewlab_render skewlab_doctest_main)
skewlab_warnings(skewlab_caption_test)
doctest_discover_tests(skewlab_caption_test TEST_PREFIX "caption: " PROPERTIES LABELS render)

# Animated output and the handout (app/encode, app/headless/handout): decoded back with giflib and
# libavformat and compared with the PNG render; the handout opened in headless chromium.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG_DECODE REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(GIF 5 REQUIRED)
add_executable(skewlab_animation_tests animation_tests.cpp handout_browser_test.cpp)
target_link_libraries(skewlab_animation_tests PRIVATE skewlab_headless GIF::GIF PkgConfig::FFMPEG_DECODE skewlab_doctest_main)
target_include_directories(skewlab_animation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(skewlab_animation_tests PRIVATE
  SKEWLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  SKEWLAB_EXE="$<TARGET_FILE:skewlab>")
add_dependencies(skewlab_animation_tests skewlab)
skewlab_warnings(skewlab_animation_tests)
doctest_discover_tests(skewlab_animation_tests TEST_PREFIX "animation: " PROPERTIES LABELS render)

# For looking at frames: skewlab_animation_frames FILE OUTDIR [EVERY] (not a test, built on demand).
add_executable(skewlab_animation_frames EXCLUDE_FROM_ALL animation_frames.cpp)
target_link_libraries(skewlab_animation_frames PRIVATE skewlab_headless GIF::GIF PkgConfig::FFMPEG_DECODE)
skewlab_warnings(skewlab_animation_frames)
