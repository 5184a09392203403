// The composition root: the table of skewlab subcommands and the top-level dispatcher. It is the one
// file that sees every layer (cli/, headless/, gui/), so it lives beside main.cpp, in no library.
// It does NOT parse any subcommand's flags (each command does) or map exceptions itself
// (cli::runMappingErrors does).
#include "commands.hpp"

#include "cli/args.hpp"
#include "cli/decompose_command.hpp"
#include "cli/inspect_command.hpp"
#include "cli/policies_command.hpp"
#include "cli/world_command.hpp"
#include "gui/app_command.hpp"
#include "gui/story_frames.hpp"
#include "headless/render_command.hpp"

#include <functional>
#include <iostream>

namespace skewlab {
namespace {

using cli::kExitOk;
using cli::kExitUsage;

struct Subcommand {
  std::string_view name;
  std::string_view summary;
  std::function<int(std::vector<std::string>)> run;
};

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> table{
      {"world", "world matrices, determinants and axis angles of a scene under a policy", cli::runWorldCommand},
      {"policies", "the policy catalogue (engine, setting, formula, source); which agree on a scene",
       cli::runPoliciesCommand},
      {"decompose", "M = T F R U K Uᵀ of one matrix, each factor labelled", cli::runDecomposeCommand},
      {"inspect", "a glTF file's nodes: world axes, skew and det under glTF's chain and a policy; who shears and why",
       cli::runInspectCommand},
      {"render", "frames without a display (OSMesa) to PNG, GIF, MP4 or a handout: scenes, policies, sweeps, every lesson",
       // The story's frames are the app's presenter mode run headless, so the app (gui/) draws them.
       [](std::vector<std::string> args) { return headless::runRenderCommand(std::move(args), gui::hostedLessonFrames()); }},
      {"app", "the interactive classroom app (GLFW + Dear ImGui); --frames N runs it headlessly",
       gui::runAppCommand},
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
  const std::string command = args.empty() ? "" : args.front();
  const std::string where = command.empty() || command[0] == '-' ? "skewlab" : "skewlab " + command;
  return cli::runMappingErrors(where, [&]() -> int {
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
    throw cli::UsageError("unknown command \"" + command + "\"");
  });
}

}  // namespace skewlab
