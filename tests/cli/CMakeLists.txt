# The skewlab executable driven from the outside: output formats, exit codes, error lines; and
# the CLI's shared parsing (skewlab_cli: sizes, exit-code mapping) tested as a library.
file(GLOB SKEWLAB_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(skewlab_cli_tests ${SKEWLAB_CLI_TEST_SOURCES})
target_link_libraries(skewlab_cli_tests PRIVATE skewlab_cli skewlab_lessons skewlab::core skewlab_doctest_main nlohmann_json::nlohmann_json)
target_include_directories(skewlab_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_compile_definitions(skewlab_cli_tests PRIVATE SKEWLAB_EXE="$<TARGET_FILE:skewlab>" SKEWLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(skewlab_cli_tests skewlab)
skewlab_warnings(skewlab_cli_tests)
doctest_discover_tests(skewlab_cli_tests PROPERTIES LABELS cli)

# README's policy table is generated from the tool's output (scripts/policy_table.py): it must match.
add_test(NAME cli.readme_policy_table_is_generated
  COMMAND ${SKEWLAB_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/policy_table.py $<TARGET_FILE:skewlab>
          ${PROJECT_SOURCE_DIR}/README.md --check)
set_tests_properties(cli.readme_policy_table_is_generated PROPERTIES LABELS cli)
