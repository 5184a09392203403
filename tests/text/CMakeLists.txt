# Text tests (label: text): app/text without GL or ImGui. The catalogue's two languages (keys,
# placeholders, fallback) and the --lang / locale parser; core's prose keyed to its Chinese; the
# number formatters (one family for panels, captions, matrices lines and the CLI; std only,
# header-only).
add_executable(skewlab_catalogue_test catalogue_test.cpp)
target_link_libraries(skewlab_catalogue_test PRIVATE skewlab_text skewlab_doctest_main)
skewlab_warnings(skewlab_catalogue_test)
doctest_discover_tests(skewlab_catalogue_test TEST_PREFIX "text: " PROPERTIES LABELS text)

add_executable(skewlab_core_text_test core_text_test.cpp)
target_link_libraries(skewlab_core_text_test PRIVATE skewlab_text skewlab::core skewlab_doctest_main)
skewlab_warnings(skewlab_core_text_test)
doctest_discover_tests(skewlab_core_text_test TEST_PREFIX "text: " PROPERTIES LABELS text)

add_executable(skewlab_number_format_test number_format_test.cpp)
target_include_directories(skewlab_number_format_test PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(skewlab_number_format_test PRIVATE skewlab::core skewlab_doctest_main)
skewlab_warnings(skewlab_number_format_test)
doctest_discover_tests(skewlab_number_format_test TEST_PREFIX "text: " PROPERTIES LABELS text)
