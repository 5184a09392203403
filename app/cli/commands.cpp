#include "cli/commands.hpp"

#include "cli/args.hpp"
#include "cli/decompose_command.hpp"
#include "cli/world_command.hpp"
#include "headless/render_command.hpp"
#ifdef SKEWLAB_HAVE_GUI
#include "gui/app_command.hpp"
#endif

#include <exception>
#include <functional>
#include <iostream>

namespace skewlab::cli {
namespace {

struct Subcommand {
  std::string_view name;
  std::string_view summary;
  std::function<int(std::vector<std::string>)> run;
};

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> table{
      {"world", "world matrices, determinants and axis angles of a scene under a policy", runWorldCommand},
      {"decompose", "M = T F R U K Uᵀ of one matrix, each factor labelled", runDecomposeCommand},
      {"render", "lesson frames to PNG without a display (OSMesa): scenes, policies, sweeps, factor chain",
       headless::runRenderCommand},
#ifdef SKEWLAB_HAVE_GUI
      {"app", "the interactive classroom app (GLFW + Dear ImGui); --frames N runs it headlessly",
       gui::runAppCommand},
#endif
  };
  return table;
}

std::string topHelp() {
  std::string s =
      "skewlab: how transforms accumulate down a hierarchy, and how a parent's non-uniform scale\n"
      "turns a child's rotation into skew.\n\n"
      "usage: skewlab <command> [options]      (skewlab <command> --help for its options)\n\ncommands:\n";
  for (const auto& c : subcommands()) s += "  " + std::string(c.name) + std::string(12 - c.name.size(), ' ') + std::string(c.summary) + "\n";
  s += "\n  --help      this text\n  --version   the version\n";
  return s;
}

}  // namespace

int runSkewlab(std::vector<std::string> args) {
  std::string command = args.empty() ? "" : args.front();
  try {
    if (args.empty()) {
      std::cerr << topHelp();
      return kExitUsage;
    }
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << topHelp();
      return kExitOk;
    }
    if (command == "--version") {
      std::cout << "skewlab " << SKEWLAB_VERSION << "\n";
      return kExitOk;
    }
    for (const auto& c : subcommands())
      if (c.name == command) return c.run(std::vector<std::string>(args.begin() + 1, args.end()));
    throw UsageError("unknown command \"" + command + "\"");
  } catch (const UsageError& e) {
    const std::string where = command.empty() || command[0] == '-' ? "skewlab" : "skewlab " + command;
    std::cerr << where << ": " << e.what() << " (see '" << where << " --help')\n";
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "skewlab: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "skewlab: internal error: " << e.what() << "\n";
    return 70;  // EX_SOFTWARE
  }
}

}  // namespace skewlab::cli
