#pragma once
// The one way skewlab's subcommands read their arguments: a CLI11 app (CLI11::CLI11, Debian's
// libcli11-dev) set up the same way for every command, with our error texts.
//
// What it does:
//   * one definition per flag: the Parser's add* calls define a flag, its value's name and its help
//     line; --help is generated from them, between a prose header and footer the command writes;
//   * "--flag VALUE" and "--flag=VALUE" are the same; a single-valued flag given twice keeps the
//     last; a repeatable one (addRepeated, e.g. --set) keeps every value in order, one per flag;
//   * values are read by our strict parsers (parseNumber, parseInteger, parseImageSize, or the
//     command's own), whose UsageError messages reach the user unchanged;
//   * CLI11's refusals become UsageErrors in our words: `unknown argument "--foo"` (also for a
//     stray positional), `--mode needs a value`, `--json takes no value`;
//   * -h / --help anywhere before a "--" prints the help on stdout, whatever else the line holds;
//     after "--" nothing is a flag (an unknown argument, or the positional's value);
//   * rules between flags after parsing, with our messages: atMostOne ("cannot be combined"),
//     oneOf ("give one of A, B or C"), needs ("--step needs --story").
// What it does NOT do: print errors or choose exit codes (cli::runMappingErrors does), use
// CLI11's required/excludes/needs/validators (their messages are CLI11's), read config files or
// environment variables, accept abbreviations of long flags, or dispatch subcommands (commands.cpp).
// CLI11 itself is parser.cpp's alone: commands hold its options as opaque handles.

#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace skewlab::cli {

class Parser {
 public:
  /// `where` is the command as typed ("skewlab world"), shown in the usage line. `header` is the
  /// prose under the usage line, `footer` the prose after the flags (either may be empty).
  Parser(std::string where, std::string header, std::string footer = {});
  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;
  ~Parser();

  /// A text value. `valueName` names it in the help ("--scene S").
  CLI::Option* addText(const std::string& flag, std::string& target, const std::string& help, const std::string& valueName = "TEXT");
  CLI::Option* addText(const std::string& flag, std::optional<std::string>& target, const std::string& help,
                       const std::string& valueName = "TEXT");
  /// A repeatable text value: every occurrence appends one value ("--set A --set B").
  CLI::Option* addRepeated(const std::string& flag, std::vector<std::string>& target, const std::string& help,
                           const std::string& valueName = "TEXT");
  /// A flag without a value; "--flag=..." is refused ("--json takes no value").
  CLI::Option* addFlag(const std::string& flag, bool& target, const std::string& help);
  /// An integer in [lo, hi], read by parseInteger (its messages name `flag`).
  CLI::Option* addInteger(const std::string& flag, int& target, long long lo, long long hi, const std::string& help,
                          const std::string& valueName = "N");
  CLI::Option* addInteger(const std::string& flag, std::optional<int>& target, long long lo, long long hi,
                          const std::string& help, const std::string& valueName = "N");
  /// The general form: `read` gets the value as given and stores it (throwing UsageError if it is
  /// wrong). Called as the value is met, in command-line order.
  CLI::Option* addValue(const std::string& flag, std::function<void(const std::string&)> read, const std::string& help,
                        const std::string& valueName);
  /// The one positional argument, e.g. decompose's MATRIX. Arguments that start with '-' and a digit
  /// or '.' ("-1 0 0; ...", "-.5") are values too. A second one throws UsageError(`secondGiven`).
  CLI::Option* addPositional(const std::string& name, std::optional<std::string>& target, const std::string& help,
                             std::string secondGiven);

  /// Parses the command's arguments (without its name). Returns false when -h/--help was given: the
  /// help is printed on stdout and the command returns kExitOk. Throws UsageError otherwise.
  [[nodiscard]] bool parse(std::vector<std::string> args);

  /// The generated help text.
  std::string help() const;

  /// The option defined for `flag` ("--scene"), e.g. by a shared helper such as addSceneOptions;
  /// nullptr when none is.
  const CLI::Option* option(const std::string& flag) const;

 private:
  std::unique_ptr<CLI::App> app_;
  std::optional<std::string>* positional_ = nullptr;
  std::string secondPositional_;
};

/// Whether the option was on the command line.
bool given(const CLI::Option* option);

/// Throws UsageError when more than one of `options` was given: `message`, or by default
/// "--a and --b cannot be combined" naming the first two given.
void atMostOne(std::initializer_list<const CLI::Option*> options, const std::string& message = {});

/// Throws UsageError when none of `options` was given: `message`, or by default
/// "give one of --a, --b or --c".
void oneOf(std::initializer_list<const CLI::Option*> options, const std::string& message = {});

/// Throws UsageError when `option` was given without any of `anyOf`: `message`, or by default
/// "--a needs --b" ("--a needs --b or --c").
void needs(const CLI::Option* option, std::initializer_list<const CLI::Option*> anyOf, const std::string& message = {});

}  // namespace skewlab::cli
