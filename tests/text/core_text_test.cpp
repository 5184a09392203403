// core_text_zh.def against core: every policy summary and family name core shows has exactly one
// Chinese row, every row still matches a string core has, and coreText answers in the current
// language (Chinese, English, and the pseudo-locale's catalogue / data marks).
#include "text/catalogue.hpp"

#include <skewlab/policy.hpp>

#include <doctest/doctest.h>

#include <map>
#include <set>
#include <string>

using namespace skewlab;

namespace {

/// Core's prose the app shows through text::coreText: each policy's summary and family.
std::set<std::string> coreProse() {
  std::set<std::string> out;
  for (const PolicyInfo& info : policyCatalog()) {
    out.insert(std::string(info.summary));
    out.insert(std::string(info.family));
  }
  return out;
}

/// Restores the process-wide language when a test case ends.
struct LanguageGuard {
  text::Language saved = text::currentLanguage();
  ~LanguageGuard() { text::setLanguage(saved); }
};

}  // namespace

TEST_CASE("core text: every summary and family of core's policy catalogue has one Chinese row, and no row is stale") {
  const std::set<std::string> prose = coreProse();
  std::map<std::string, int> rows;
  for (const text::CoreTextRow& row : text::coreTextRows()) {
    ++rows[std::string(row.en)];
    CAPTURE(row.en);
    CHECK(!row.zh.empty());
    // A stale row: core's English was edited, so this translation no longer reaches the screen.
    CHECK(prose.count(std::string(row.en)) == 1);
  }
  for (const std::string& english : prose) {
    CAPTURE(english);
    CHECK(rows[english] == 1);
  }
}

TEST_CASE("core text: coreText answers in the current language") {
  LanguageGuard guard;
  const text::CoreTextRow& row = text::coreTextRows().front();
  text::setLanguage(text::Language::zh);
  CHECK(text::coreText(row.en) == row.zh);
  CHECK(text::coreText("not core prose") == "not core prose");  // no row: shown as it is
  text::setLanguage(text::Language::en);
  CHECK(text::coreText(row.en) == row.en);
  text::setLanguage(text::Language::pseudo);
  CHECK(text::coreText(row.en) == "\u27E6" + std::string(row.en) + "\u27E7");            // through the catalogue
  CHECK(text::coreText("not core prose") == "\u00AB" + std::string("not core prose") + "\u00BB");  // data
}
