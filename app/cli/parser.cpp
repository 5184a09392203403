#include "cli/parser.hpp"

#include "cli/args.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

namespace skewlab::cli {
namespace {

// CLI11's formatter with the usage line first ("usage: skewlab world [OPTIONS]"), then the
// command's prose, the flags and the footer.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() {
    label("Usage", "usage");
    column_width(28);
  }
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    std::stringstream out;
    out << make_usage(app, name) << "\n";
    if (!app->get_description().empty()) out << app->get_description() << "\n";
    out << make_positionals(app) << make_groups(app, mode) << make_subcommands(app, mode);
    if (!app->get_footer().empty()) out << "\n" << app->get_footer() << "\n";
    return out.str();
  }
};

// "-x", "--x", "--x=1": what the user meant as a flag. "-1 0 0; ..." and "-.5" are values.
bool looksLikeFlag(const std::string& arg) {
  return arg.size() > 1 && arg[0] == '-' && !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');
}

// CLI11's ArgumentMismatch texts (CLI/Error.hpp) name the option before ": " or " was given".
std::string optionNamed(const std::string& message, const std::string& separator) {
  const auto at = message.find(separator);
  return at == std::string::npos ? std::string() : message.substr(0, at);
}

[[noreturn]] void throwInOurWords(const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr) {
    if (what.size() > 8 && what.compare(what.size() - 8, 8, " missing") == 0) {
      const std::string name = optionNamed(what, ": ");
      if (!name.empty()) throw UsageError(name + " needs a value");
    }
    const std::string name = optionNamed(what, " was given a disallowed flag override");  // "json", no dashes
    if (!name.empty()) throw UsageError((name.size() == 1 ? "-" : "--") + name + " takes no value");
  }
  throw UsageError(what);
}

std::string names(std::vector<const CLI::Option*> options, const char* lastJoin) {
  std::string out;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (i > 0) out += i + 1 == options.size() ? lastJoin : ", ";
    out += options[i]->get_name();
  }
  return out;
}

}  // namespace

Parser::Parser(std::string where, std::string header, std::string footer)
    : app_(std::make_unique<CLI::App>(std::move(header), std::move(where))) {
  app_->formatter(std::make_shared<HelpFormatter>());
  app_->set_help_flag("-h,--help", "this text");
  app_->allow_extras();  // reported by parse() as unknown arguments, in our words
  app_->footer(std::move(footer));
}

Parser::~Parser() = default;

CLI::Option* Parser::addValue(const std::string& flag, std::function<void(const std::string&)> read, const std::string& help,
                              const std::string& valueName) {
  return app_
      ->add_option_function<std::string>(
          flag, [read = std::move(read)](const std::string& value) { read(value); }, help)
      ->type_name(valueName)
      ->trigger_on_parse()  // each occurrence read in command-line order; the last one stays
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CLI::Option* Parser::addText(const std::string& flag, std::string& target, const std::string& help, const std::string& valueName) {
  return addValue(flag, [&target](const std::string& v) { target = v; }, help, valueName);
}

CLI::Option* Parser::addText(const std::string& flag, std::optional<std::string>& target, const std::string& help,
                             const std::string& valueName) {
  return addValue(flag, [&target](const std::string& v) { target = v; }, help, valueName);
}

CLI::Option* Parser::addRepeated(const std::string& flag, std::vector<std::string>& target, const std::string& help,
                                 const std::string& valueName) {
  return addValue(flag, [&target](const std::string& v) { target.push_back(v); }, help, valueName);
}

CLI::Option* Parser::addFlag(const std::string& flag, bool& target, const std::string& help) {
  return app_->add_flag(flag, target, help)->disable_flag_override();
}

CLI::Option* Parser::addInteger(const std::string& flag, int& target, long long lo, long long hi, const std::string& help,
                                const std::string& valueName) {
  return addValue(flag, [&target, flag, lo, hi](const std::string& v) { target = static_cast<int>(parseInteger(v, flag, lo, hi)); },
                  help, valueName);
}

CLI::Option* Parser::addInteger(const std::string& flag, std::optional<int>& target, long long lo, long long hi,
                                const std::string& help, const std::string& valueName) {
  return addValue(flag, [&target, flag, lo, hi](const std::string& v) { target = static_cast<int>(parseInteger(v, flag, lo, hi)); },
                  help, valueName);
}

CLI::Option* Parser::addPositional(const std::string& name, std::optional<std::string>& target, const std::string& help,
                                   std::string secondGiven) {
  positional_ = &target;
  secondPositional_ = std::move(secondGiven);
  return addText(name, target, help, "");
}

std::string Parser::help() const { return app_->help(); }

const CLI::Option* Parser::option(const std::string& flag) const { return app_->get_option_no_throw(flag); }

bool Parser::parse(std::vector<std::string> args) {
  const auto end = std::find(args.begin(), args.end(), "--");
  if (std::any_of(args.begin(), end, [](const std::string& a) { return a == "-h" || a == "--help"; })) {
    std::cout << help();
    return false;
  }
  std::reverse(args.begin(), args.end());  // CLI::App::parse takes the arguments last first
  try {
    app_->parse(args);
  } catch (const CLI::CallForHelp&) {
    std::cout << help();
    return false;
  } catch (const CLI::ParseError& e) {
    throwInOurWords(e);
  }
  // What CLI11 did not match, in command-line order: unknown flags, or values no positional takes.
  bool separatorSeen = false;  // "--" itself; what follows it is no flag to CLI11, so unknown or positional here
  for (const std::string& extra : app_->remaining()) {
    if (extra == "--" && !separatorSeen) {
      separatorSeen = true;
      continue;
    }
    if (positional_ == nullptr || looksLikeFlag(extra)) throw UsageError("unknown argument \"" + extra + "\"");
    if (*positional_) throw UsageError(secondPositional_);
    *positional_ = extra;
  }
  return true;
}

bool given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

void atMostOne(std::initializer_list<const CLI::Option*> options, const std::string& message) {
  std::vector<const CLI::Option*> seen;
  for (const CLI::Option* o : options)
    if (given(o)) seen.push_back(o);
  if (seen.size() > 1) throw UsageError(message.empty() ? names({seen[0], seen[1]}, " and ") + " cannot be combined" : message);
}

void oneOf(std::initializer_list<const CLI::Option*> options, const std::string& message) {
  if (std::none_of(options.begin(), options.end(), given))
    throw UsageError(message.empty() ? "give one of " + names(options, " or ") : message);
}

void needs(const CLI::Option* option, std::initializer_list<const CLI::Option*> anyOf, const std::string& message) {
  if (given(option) && std::none_of(anyOf.begin(), anyOf.end(), given))
    throw UsageError(message.empty() ? option->get_name() + " needs " + names(anyOf, " or ") : message);
}

}  // namespace skewlab::cli
