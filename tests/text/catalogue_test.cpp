// The catalogue's two languages: every key has English and Chinese, the Chinese rows are strings.def's
// keys once each and in its order, both languages keep the same printf placeholders, tr() answers in
// the current language, and the locale / --lang parser. (The pseudo-locale is tested in tests/gui.)
#include "text/catalogue.hpp"
#include "text/columns.hpp"
#include "text/phrase.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace skewlab;

namespace {

/// The printf conversions of `format` as (argument position, spec without the position), sorted by
/// position: "%2$s" and "%s" in second place both give (2, "%s"). "%%" is kept as (0, "%%") in order.
std::vector<std::pair<int, std::string>> placeholders(std::string_view format) {
  std::vector<std::pair<int, std::string>> out;
  int next = 1;
  for (std::size_t i = 0; i < format.size(); ++i) {
    if (format[i] != '%') continue;
    std::size_t j = i + 1;
    int position = 0;
    std::size_t k = j;
    while (k < format.size() && std::isdigit(static_cast<unsigned char>(format[k]))) ++k;
    if (k > j && k < format.size() && format[k] == '$') {
      position = std::stoi(std::string(format.substr(j, k - j)));
      j = k + 1;
    }
    std::string spec = "%";
    while (j < format.size() && std::strchr("-+ #0'", format[j]) != nullptr) spec += format[j++];
    while (j < format.size() && (std::isdigit(static_cast<unsigned char>(format[j])) || format[j] == '.' || format[j] == '*')) spec += format[j++];
    while (j < format.size() && std::strchr("hlLqjzt", format[j]) != nullptr) spec += format[j++];
    if (j >= format.size()) break;
    spec += format[j];
    if (format[j] == '%') out.emplace_back(0, "%%");
    else if (std::strchr("diouxXeEfFgGaAcsp", format[j]) != nullptr) out.emplace_back(position > 0 ? position : next++, spec);
    else spec.clear();  // a lone '%' before other text ("100 %)") is text, not a conversion
    i = j;
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

}  // namespace

TEST_CASE("catalogue: the placeholder reader sees positions, flags and literal percent signs") {
  using P = std::vector<std::pair<int, std::string>>;
  CHECK(placeholders("%s and %d") == P{{1, "%s"}, {2, "%d"}});
  CHECK(placeholders("%2$s then %1$s") == P{{1, "%s"}, {2, "%s"}});
  CHECK(placeholders("f = %+.0f, %zu, %.2f") == P{{1, "%+.0f"}, {2, "%zu"}, {3, "%.2f"}});
  CHECK(placeholders("%d %%") == P{{0, "%%"}, {1, "%d"}});
  CHECK(placeholders("(Ctrl+0: 100 %)").empty());
  // It can fail: a changed conversion, a lost argument.
  CHECK(placeholders("%d") != placeholders("%s"));
  CHECK(placeholders("%s %s") != placeholders("%s"));
}

TEST_CASE("catalogue: every key has English and Chinese, with the same printf placeholders") {
  const auto rows = text::catalogueRows();
  REQUIRE(rows.size() == text::kTextCount);
  for (const text::CatalogueRow& row : rows) {
    CAPTURE(row.key);
    CHECK_FALSE(row.en.empty());
    CHECK_FALSE(row.zh.empty());  // strings_zh.def lacks this key
    CHECK(placeholders(row.zh) == placeholders(row.en));
  }
}

TEST_CASE("catalogue: strings_zh.def has each key of strings.def once, in the same order") {
  const auto zhKeys = text::chineseRowKeys();
  const auto rows = text::catalogueRows();
  std::set<std::string_view> seen;
  for (std::string_view key : zhKeys) {
    CAPTURE(key);
    CHECK(seen.insert(key).second);  // a second row for one key would silently win
  }
  CHECK(zhKeys.size() == rows.size());
  // Same order (the merge rule of the two files): the Chinese keys are a subsequence of English's.
  std::size_t at = 0;
  for (std::string_view key : zhKeys) {
    while (at < rows.size() && rows[at].key != key) ++at;
    CAPTURE(key);
    CHECK(at < rows.size());
  }
}

TEST_CASE("catalogue: tr answers in the current language, Chinese falls back to English only where a row is missing") {
  text::setLanguage(text::Language::zh);
  CHECK(std::string(text::tr(text::TextId::window_hierarchy)) == "层级");
  CHECK(text::phrase(text::TextId::render_factor_chain_caption, "B") == "B 的分解因子链");
  CHECK(text::label(text::TextId::popup_cancel, "cancel") == "取消###cancel");
  text::setLanguage(text::Language::en);
  CHECK(std::string(text::tr(text::TextId::window_hierarchy)) == "Hierarchy");
  CHECK(std::string(text::tr(text::TextId::window_hierarchy, text::Language::zh)) == "层级");
  // Every row differs between the languages unless it is symbols only (keys, formulas, "x").
  int same = 0;
  for (const text::CatalogueRow& row : text::catalogueRows()) same += row.en == row.zh ? 1 : 0;
  CHECK(same < 40);
}

TEST_CASE("catalogue: --lang names and the locale choose the language") {
  CHECK(text::parseLanguageName("en") == text::Language::en);
  CHECK(text::parseLanguageName("zh") == text::Language::zh);
  CHECK_FALSE(text::parseLanguageName("ZH").has_value());
  CHECK_FALSE(text::parseLanguageName("pseudo").has_value());
  CHECK_FALSE(text::parseLanguageName("").has_value());
  CHECK(text::languageName(text::Language::zh) == "zh");
  CHECK(text::languageName(text::Language::en) == "en");

  using text::languageFromLocale;
  CHECK(languageFromLocale(nullptr, nullptr, nullptr) == text::Language::en);
  CHECK(languageFromLocale("", "", "") == text::Language::en);
  CHECK(languageFromLocale(nullptr, nullptr, "zh_CN.UTF-8") == text::Language::zh);
  CHECK(languageFromLocale(nullptr, nullptr, "zh") == text::Language::zh);
  CHECK(languageFromLocale(nullptr, "zh_TW.UTF-8", "en_US.UTF-8") == text::Language::zh);
  CHECK(languageFromLocale("C", "zh_CN.UTF-8", "zh_CN.UTF-8") == text::Language::en);  // LC_ALL wins
  CHECK(languageFromLocale("", "", "zh_SG") == text::Language::zh);                   // empty is unset
  CHECK(languageFromLocale("en_GB.UTF-8", nullptr, nullptr) == text::Language::en);
  CHECK(languageFromLocale(nullptr, nullptr, "C.UTF-8") == text::Language::en);
  CHECK(languageFromLocale(nullptr, nullptr, "POSIX") == text::Language::en);
}

TEST_CASE("columns: monospace cells of names, CJK counted twice") {
  CHECK(text::displayColumns("") == 0);
  CHECK(text::displayColumns("B") == 1);
  CHECK(text::displayColumns("abc") == 3);
  CHECK(text::displayColumns("\xC3\xA9t\xC3\xA9") == 3);   // "été": two-byte letters, one cell each
  CHECK(text::displayColumns("父节点A") == 7);             // three ideographs (9 bytes) and A
  CHECK(text::displayColumns("\xEF\xBC\x9A") == 2);        // U+FF1A full-width colon
  CHECK(text::displayColumns("\xE2\x88\xA0xy") == 3);      // U+2220 angle sign is narrow
}
