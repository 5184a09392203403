# Audits of the build and its test suite (label packages, every test here).
# The package audit: every system file that the app, `render`, the handout and the tests opened or
# ran while scripts/test.sh ran the release suite under strace, and every library that the build's
# ELF files link, must come from scripts/common.sh's package list or from one of its dependencies
# (tests/packages/audit.py). Without that trace (ctest run by hand) both audit tests are skipped and
# say why.
set(SKEWLAB_PACKAGE_TRACE ${CMAKE_BINARY_DIR}/package-trace.log CACHE INTERNAL "")
set(audit ${SKEWLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/audit.py
    --packages-from ${PROJECT_SOURCE_DIR}/scripts/common.sh --trace ${SKEWLAB_PACKAGE_TRACE}
    --build-dir ${CMAKE_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR})
add_test(NAME packages.audit COMMAND ${audit})
# The same audit on the list without the Chinese font, which the list once lacked: it must name the
# font file and its package.
add_test(NAME packages.audit_names_a_missing_package COMMAND ${audit} --without fonts-wqy-microhei)
set_tests_properties(packages.audit_names_a_missing_package PROPERTIES
  PASS_REGULAR_EXPRESSION "wqy-microhei[.]ttc belongs to fonts-wqy-microhei, which is not in")
set_tests_properties(packages.audit packages.audit_names_a_missing_package PROPERTIES
  LABELS packages SKIP_RETURN_CODE 77)

# Every test's label is the folder whose CMakeLists.txt registered it (tests/CMakeLists.txt), read
# from ctest's own list of this build's tests (test_labels.py).
add_test(NAME packages.test_labels_are_folders
  COMMAND ${SKEWLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_labels.py --ctest ${CMAKE_CTEST_COMMAND}
          --build-dir ${CMAKE_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR} --self packages.test_labels_are_folders)
set_tests_properties(packages.test_labels_are_folders PROPERTIES LABELS packages)

# Every doctest case name is whole in CTest: a ';' would split it into tests that run nothing.
add_test(NAME packages.test_names_are_whole
  COMMAND ${SKEWLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_names.py --source-dir ${PROJECT_SOURCE_DIR})
set_tests_properties(packages.test_names_are_whole PROPERTIES LABELS packages)
