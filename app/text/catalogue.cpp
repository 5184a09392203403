// The catalogue's table, built from strings.def at compile time.
#include "catalogue.hpp"

#include <array>
#include <cstdlib>
#include <string>

namespace skewlab::text {

namespace {

/// strings_zh.def's rows placed at their keys' indices (a key strings.def lacks fails the build).
constexpr std::array<std::string_view, kTextCount> kChinese = [] {
  std::array<std::string_view, kTextCount> zh{};
#define SKEWLAB_ZH(key, text) zh[static_cast<std::size_t>(TextId::key)] = text;
#include "strings_zh.def"
#undef SKEWLAB_ZH
  return zh;
}();

constexpr std::string_view kChineseKeys[] = {
#define SKEWLAB_ZH(key, text) #key,
#include "strings_zh.def"
#undef SKEWLAB_ZH
};

constexpr std::array<CatalogueRow, kTextCount> kRows = {{
#define SKEWLAB_TEXT(key, en) {#key, en, kChinese[static_cast<std::size_t>(TextId::key)]},
#include "strings.def"
#undef SKEWLAB_TEXT
}};

constexpr CoreTextRow kCoreTextRows[] = {
#define SKEWLAB_CORE_ZH(en, zh) {en, zh},
#include "core_text_zh.def"
#undef SKEWLAB_CORE_ZH
};

Language gLanguage = Language::en;


constexpr const char* kPseudoOpen = "\xE2\x9F\xA6";   // U+27E6 MATHEMATICAL LEFT WHITE SQUARE BRACKET
constexpr const char* kPseudoClose = "\xE2\x9F\xA7";  // U+27E7
constexpr const char* kDataOpen = "\xC2\xAB";          // U+00AB «
constexpr const char* kDataClose = "\xC2\xBB";         // U+00BB »

/// The pseudo-locale's rows, built on first use and alive for the process (tr returns pointers).
const std::array<std::string, kTextCount>& pseudoRows() {
  static const std::array<std::string, kTextCount> rows = [] {
    std::array<std::string, kTextCount> out;
    for (std::size_t i = 0; i < kTextCount; ++i) out[i] = kPseudoOpen + std::string(kRows[i].en) + kPseudoClose;
    return out;
  }();
  return rows;
}

}  // namespace

std::span<const CatalogueRow> catalogueRows() { return kRows; }
std::span<const std::string_view> chineseRowKeys() { return kChineseKeys; }

std::optional<Language> parseLanguageName(std::string_view name) {
  if (name == "en") return Language::en;
  if (name == "zh") return Language::zh;
  return std::nullopt;
}

std::string_view languageName(Language language) {
  switch (language) {
    case Language::zh: return "zh";
    case Language::pseudo: return "pseudo";
    case Language::en: break;
  }
  return "en";
}

Language languageFromLocale(const char* lcAll, const char* lcMessages, const char* lang) {
  for (const char* value : {lcAll, lcMessages, lang}) {
    if (value == nullptr || *value == '\0') continue;
    return std::string_view(value).starts_with("zh") ? Language::zh : Language::en;
  }
  return Language::en;
}

Language languageFromEnvironment() {
  return languageFromLocale(std::getenv("LC_ALL"), std::getenv("LC_MESSAGES"), std::getenv("LANG"));
}

void setLanguage(Language language) { gLanguage = language; }
Language currentLanguage() { return gLanguage; }

const char* tr(TextId id, Language language) {
  const auto i = static_cast<std::size_t>(id);
  if (i >= kTextCount) return "";
  if (language == Language::pseudo) return pseudoRows()[i].c_str();
  // string_views over string literals: the literal's NUL follows the view.
  if (language == Language::zh && !kRows[i].zh.empty()) return kRows[i].zh.data();
  return kRows[i].en.data();
}

const char* tr(TextId id) { return tr(id, gLanguage); }

std::string label(std::string_view shownText, std::string_view id) {
  std::string out(shownText);
  out += "###";
  out += id;
  return out;
}

std::string label(TextId text, std::string_view id) { return label(std::string_view(tr(text)), id); }

std::span<const CoreTextRow> coreTextRows() { return kCoreTextRows; }

std::string coreText(std::string_view english) {
  for (const CoreTextRow& row : kCoreTextRows) {
    if (row.en != english) continue;
    if (gLanguage == Language::zh) return std::string(row.zh);
    if (gLanguage == Language::pseudo) return kPseudoOpen + std::string(row.en) + kPseudoClose;
    return std::string(row.en);
  }
  return verbatim(english);
}

std::string verbatim(std::string_view data) {
  if (gLanguage != Language::pseudo) return std::string(data);
  return kDataOpen + std::string(data) + kDataClose;
}

}  // namespace skewlab::text
