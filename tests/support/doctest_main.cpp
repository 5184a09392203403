// doctest's runner (main and the framework's implementation), compiled once as skewlab_doctest_main
// and linked into every doctest executable; the test files include <doctest/doctest.h> only.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
