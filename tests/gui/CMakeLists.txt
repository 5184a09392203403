# GUI tests (label gui, every test here): `skewlab app` (skewlab_gui_dev, the same code and flags as
# its own executable) driven by input scripts, headless and in the real GLFW window under Xvfb:
# state checks (the dumped scene / policy after scripted input, against core's numbers), error
# exits, Xvfb, and the whole UI's goldens (render.app_abc*: screenshots/app-abc.png and
# app-abc-zh.png; the bless-goldens target, tests/CMakeLists.txt, re-blesses them with the others).

# The data behind the panels, without a window: the lesson registry, the Snuggle tab's row model
# against core's candidate matrices, the catalogue's pseudo-locale, the factor-chain view's caption,
# the story's steps and narrations against core (doctest). The catalogue itself is tests/text's.
add_executable(skewlab_gui_unit_tests gui_unit_tests.cpp)
target_link_libraries(skewlab_gui_unit_tests PRIVATE skewlab_gui skewlab_doctest_main)
skewlab_warnings(skewlab_gui_unit_tests)
doctest_discover_tests(skewlab_gui_unit_tests TEST_PREFIX "gui.unit: " PROPERTIES LABELS gui)

# The golden comparator as a command (ACTUAL GOLDEN DIFF): scripts/fresh-check.sh holds run.sh's
# first frame in a fresh root to its golden with it.
add_executable(skewlab_gui_image_compare image_compare.cpp)
target_link_libraries(skewlab_gui_image_compare PRIVATE skewlab_headless)
skewlab_warnings(skewlab_gui_image_compare)

# The text check: a pseudo-locale run logs every text ImGui drew; none may bypass the catalogue.
add_executable(skewlab_gui_text_check text_check.cpp)
skewlab_warnings(skewlab_gui_text_check)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports std::regex's own std::function members as maybe-uninitialized under
  # -fsanitize=address at -O2 (GCC bug 105562, a false positive inside libstdc++, fixed in 13).
  target_compile_options(skewlab_gui_text_check PRIVATE -Wno-maybe-uninitialized)
endif()

# The scenarios (scenario_tests.cpp): skewlab_gui_dev driven by the scripts in data/, each case its
# own CTest test, checked on the dumped state and against core's own evaluation. The lesson ids come
# from the registry (skewlab_gui). Xvfb cases print "SKIPPED:" (CTest: skipped) without xvfb-run.
add_executable(skewlab_gui_scenario_tests scenario_tests.cpp)
target_link_libraries(skewlab_gui_scenario_tests PRIVATE skewlab_gui skewlab_doctest_main nlohmann_json::nlohmann_json)
target_compile_definitions(skewlab_gui_scenario_tests PRIVATE
  SKEWLAB_APP_EXE="$<TARGET_FILE:skewlab_gui_dev>"
  SKEWLAB_GUI_TEXT_CHECK="$<TARGET_FILE:skewlab_gui_text_check>"
  SKEWLAB_GUI_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SKEWLAB_GUI_WORK="${CMAKE_CURRENT_BINARY_DIR}/work"
  SKEWLAB_SCREENSHOTS_DIR="${PROJECT_SOURCE_DIR}/screenshots")
add_dependencies(skewlab_gui_scenario_tests skewlab_gui_dev skewlab_gui_text_check)
skewlab_warnings(skewlab_gui_scenario_tests)
doctest_discover_tests(skewlab_gui_scenario_tests TEST_SPEC "gui.*" TEST_LIST skewlab_gui_scenarios
                       PROPERTIES LABELS gui SKIP_REGULAR_EXPRESSION "SKIPPED:")
# The two full-UI goldens (screenshots/app-abc.png, app-abc-zh.png).
doctest_discover_tests(skewlab_gui_scenario_tests TEST_SPEC "render.*" TEST_LIST skewlab_gui_goldens PROPERTIES LABELS gui)
