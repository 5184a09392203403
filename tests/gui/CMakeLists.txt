# GUI tests: `skewlab app` driven by input scripts in the headless path, a golden screenshot of the
# whole UI, and an Xvfb smoke test of the real GLFW window.
#   label gui    : state checks (the dumped scene / policy after scripted input), error exits, Xvfb
#   label render : the full-UI golden image (screenshots/app-abc.png)
# They drive skewlab_gui_dev, which is `skewlab app` as its own executable (same code, same flags).
set(SKEWLAB_APP_EXE $<TARGET_FILE:skewlab_gui_dev>)

add_executable(skewlab_gui_image_compare image_compare.cpp)

# Number formatting (a zero prints without a sign) is tested with app/text, in tests/render.
target_link_libraries(skewlab_gui_image_compare PRIVATE skewlab_headless)

# The data behind the panels, without a window: the lesson registry, the Snuggle tab's row model
# against core's candidate matrices, the catalogue's pseudo-locale, the factor-chain view's caption,
# the story's steps and narrations against core (doctest). The catalogue itself is tests/text's.
add_executable(skewlab_gui_unit_tests gui_unit_tests.cpp story_tests.cpp)
target_link_libraries(skewlab_gui_unit_tests PRIVATE skewlab_gui doctest::doctest)
skewlab_warnings(skewlab_gui_unit_tests)
doctest_discover_tests(skewlab_gui_unit_tests TEST_PREFIX "gui.unit: " PROPERTIES LABELS gui)

# The text check: a pseudo-locale run logs every text ImGui drew; none may bypass the catalogue.
add_executable(skewlab_gui_text_check text_check.cpp)
skewlab_warnings(skewlab_gui_text_check)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports std::regex's own std::function members as maybe-uninitialized under
  # -fsanitize=address at -O2 (GCC bug 105562, a false positive inside libstdc++, fixed in 13).
  target_compile_options(skewlab_gui_text_check PRIVATE -Wno-maybe-uninitialized)
endif()
skewlab_warnings(skewlab_gui_image_compare)

set(GUI_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
function(skewlab_gui_test name label)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DAPP=${SKEWLAB_APP_EXE} -DCOMPARE=$<TARGET_FILE:skewlab_gui_image_compare>
            -DTEXT_CHECK=$<TARGET_FILE:skewlab_gui_text_check> -DCASE=${name} -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data -DWORK=${GUI_WORK}
            -DSCREENSHOTS=${PROJECT_SOURCE_DIR}/screenshots -P ${CMAKE_CURRENT_SOURCE_DIR}/app_checks.cmake)
  set_tests_properties(${name} PROPERTIES LABELS ${label} SKIP_RETURN_CODE 77)
endfunction()

skewlab_gui_test(gui.drag_rotation_slider_changes_world gui)
skewlab_gui_test(gui.policy_keys_switch_policy gui)
skewlab_gui_test(gui.hierarchy_reparent_by_drag_and_drop gui)
skewlab_gui_test(gui.quit_with_unsaved_changes_asks gui)
skewlab_gui_test(gui.quit_discard_changes_exits gui)
skewlab_gui_test(gui.quit_ctrl_q_cancel_keeps_running gui)
skewlab_gui_test(gui.quit_clean_scene_exits gui)
skewlab_gui_test(gui.discard_then_cancel_open_keeps_unsaved gui)
skewlab_gui_test(gui.snuggle_reference_resets_on_selection gui)
skewlab_gui_test(gui.view_text_stays_readable gui)
skewlab_gui_test(gui.polar_view_shows_core_step_norms gui)
skewlab_gui_test(gui.bad_scene_file_exits_1 gui)
skewlab_gui_test(gui.bad_script_exits_1 gui)
skewlab_gui_test(gui.usage_errors_exit_2 gui)
skewlab_gui_test(gui.xvfb_window_smoke gui)
# Under the asan preset, the windowed run goes through Xvfb's GLX and Mesa's llvmpipe JIT, whose
# allocations LeakSanitizer cannot attribute (frames in JIT code, no module to suppress). Leak
# checking covers the headless app and `skewlab render`; this one test keeps ASan/UBSan, not LSan.
set_tests_properties(gui.xvfb_window_smoke PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
skewlab_gui_test(gui.xvfb_window_script_and_text_size gui)
set_tests_properties(gui.xvfb_window_script_and_text_size PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
skewlab_gui_test(gui.every_lesson_renders_headless gui)
skewlab_gui_test(gui.pseudo_locale_every_text_from_catalogue gui)
skewlab_gui_test(gui.presenter_keys_step_through_the_story gui)
skewlab_gui_test(gui.language_from_option_and_locale gui)
skewlab_gui_test(gui.view_language_switches_live gui)
set_tests_properties(gui.view_language_switches_live PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
skewlab_gui_test(render.app_abc_golden render)
skewlab_gui_test(render.app_abc_zh_golden render)
