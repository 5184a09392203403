#pragma once
// catalogue: the one place visible text comes from (app panels, menus, tooltips, view captions).
// Every string is a row of strings.def, addressed by a TextId, so a missing or misspelt key fails
// the build rather than showing raw text. It does NOT format numbers (number_format.hpp) and does
// NOT hold CLI messages or JSON keys, which stay English.
#include <cstddef>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace skewlab::text {

/// One id per row of strings.def.
enum class TextId : int {
#define SKEWLAB_TEXT(key, en) key,
#include "strings.def"
#undef SKEWLAB_TEXT
  count_
};

inline constexpr std::size_t kTextCount = static_cast<std::size_t>(TextId::count_);

/// The languages the catalogue holds. English (strings.def) is the default and the fallback;
/// Simplified Chinese is strings_zh.def, one SKEWLAB_ZH(key, "...") row per key. `pseudo` is a
/// test locale: every row's English inside "\u27E6...\u27E7", so a screen or text log in it shows
/// at a glance (and a check proves) which visible text did not come through tr().
enum class Language { en, zh, pseudo };

/// One catalogue row: its key (the identifier's spelling) and its text in each language
/// (`zh` empty when strings_zh.def has no row for the key; a test forbids that).
struct CatalogueRow {
  std::string_view key;
  std::string_view en;
  std::string_view zh;
};

/// Every row, in strings.def order (index = TextId).
std::span<const CatalogueRow> catalogueRows();

/// The keys of strings_zh.def's rows in file order (duplicates kept, so a test can refuse them).
std::span<const std::string_view> chineseRowKeys();

/// "en" or "zh" (what --lang takes) as a Language; nullopt for anything else.
std::optional<Language> parseLanguageName(std::string_view name);
/// The option's spelling of a user language ("en", "zh"; "pseudo" for the test locale).
std::string_view languageName(Language language);

/// The language a POSIX locale asks for: the first set and non-empty of LC_ALL, LC_MESSAGES, LANG
/// (the order setlocale(LC_MESSAGES) honours); a value starting with "zh" (zh_CN.UTF-8, zh_TW,
/// zh) is Chinese, anything else (C, POSIX, en_GB, unset) English. Null pointers count as unset.
Language languageFromLocale(const char* lcAll, const char* lcMessages, const char* lang);
/// languageFromLocale of this process's environment.
Language languageFromEnvironment();

/// The language tr() answers in (process-wide; the app and render set it once per frame or run).
void setLanguage(Language language);
Language currentLanguage();

/// The visible text of `id` in the current language, NUL-terminated and alive for the process.
/// Chinese answers strings_zh.def's row, or the English one where the row is missing.
const char* tr(TextId id);
/// The text of `id` in `language`, whatever the current language is (the same fallback).
const char* tr(TextId id, Language language);

/// printf of a catalogue phrase: `id`'s placeholders (a comment on its row says which) are the
/// contract every language keeps. Longer results are cut at 511 bytes.
template <typename... Args>
std::string trf(TextId id, Args... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, tr(id), args...);
  return buf;
}

/// "text###id": an ImGui label whose identity is `id` alone, whatever language the text is in.
/// ("###", not "##": ImGui hashes everything before "##" too, so "text##id" would change its
/// identity with its translation; after "###" only the id is hashed.)
std::string label(TextId text, std::string_view id);
/// The same for text that is data rather than catalogue (a node name, a core policy name).
std::string label(std::string_view shownText, std::string_view id);

/// A row of core_text_zh.def: core's English prose (a policy summary or family name) and its Chinese.
struct CoreTextRow {
  std::string_view en;
  std::string_view zh;
};

/// Every row of core_text_zh.def, in file order (duplicates kept, so a test can refuse them).
std::span<const CoreTextRow> coreTextRows();

/// Core's English prose shown in the current language: Chinese answers its core_text_zh.def row;
/// the pseudo-locale marks text that has a row as catalogue text and text that has none as data;
/// English, and any text without a row, is shown as is (see verbatim).
std::string coreText(std::string_view english);

/// Text shown as is because it is data, not a sentence of the UI: node and scene names, file
/// paths, core's identifiers and formulas (core's prose goes through coreText). In the pseudo-locale it is marked "\u00AB...\u00BB", so
/// the text check can tell data from text that skipped the catalogue.
std::string verbatim(std::string_view data);

}  // namespace skewlab::text
