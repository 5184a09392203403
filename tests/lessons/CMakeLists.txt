# The lesson models (app/lessons) on their own: linked against skewlab_lessons only, no ImGui and no
# GL, so a model that reached into a host would not link here.
add_executable(skewlab_lessons_tests story_tests.cpp lesson_tests.cpp)
target_link_libraries(skewlab_lessons_tests PRIVATE skewlab_lessons skewlab_doctest_main)
skewlab_warnings(skewlab_lessons_tests)
doctest_discover_tests(skewlab_lessons_tests TEST_PREFIX "lessons: " PROPERTIES LABELS lessons)
