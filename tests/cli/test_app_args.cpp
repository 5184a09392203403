// `skewlab app`'s flags on cli::Parser, from outside: the rules between flags keep their messages
// (all checked before a window or an OSMesa context is asked for, so no display is needed), and
// --flag=value runs the same app as --flag value. The scripted app runs are in tests/gui.
#include <doctest/doctest.h>

#include "run_process.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using skewlab::test::runCommand;

namespace {

skewlab::test::ProcessResult runApp(const std::string& args) {
  return runCommand("env -u DISPLAY " + std::string(SKEWLAB_EXE) + " app " + args);
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("app: wrong flags and combinations exit 2 with one line, before any window or context") {
  struct Case {
    std::string args;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"--no-such-flag", "skewlab app: unknown argument \"--no-such-flag\" (see 'skewlab app --help')"},
      {"--frames", "--frames needs a value"},
      {"--split=yes", "--split takes no value"},
      {"--frames=0 --screenshot x.png", "--frames: 0 is out of range [1, 1000000]"},
      {"--text-size 99", "--text-size: 99 is out of range [100, 130]"},
      {"--size=12 --frames 2 --screenshot x.png", "--size \"12\": expected WxH, e.g. 1280x720"},
      {"--policy=nonsense", "unknown mode \"nonsense\""},
      {"--lesson dance", "unknown lesson \"dance\""},
      {"--lang=fr", "--lang wants en or zh, not \"fr\""},
      {"--step 2", "--step N belongs to --story"},
      {"--story --step 99", "--step: 99 is out of range [1, "},
      {"--frames 2", "--frames needs --screenshot FILE.png, --dump-state FILE.json and/or --text-log FILE"},
      {"--frames 2 --window-frames 3 --screenshot x.png", "--frames (headless) cannot be combined with --window-frames"},
      {"--frames=2 --benchmark-frames=3 --screenshot x.png", "--frames (headless) cannot be combined with"},
      {"--script s.txt", "--script needs --frames N (headless) or --window-frames N (the window)"},
      {"--screenshot x.png", "--screenshot needs --frames N (headless) or --window-frames N (window)"},
      {"--window-frames 2 --text-log t.txt", "--text-log needs --frames N (headless)"},
      {"--frames 2 --screenshot x.jpg", "--screenshot wants a .png file, not \"x.jpg\""},
      {"--set Z.rotation.z=3 --frames 2 --screenshot x.png", "unknown node \"Z\""},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const auto r = runApp(c.args);
    CHECK(r.exitCode == 2);
    CHECK(r.out.empty());
    CHECK_MESSAGE(r.err.find(c.expected) != std::string::npos, r.err);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("app: --flag=value and --flag value run the same app (the same state dump)") {
  const auto dir = std::filesystem::temp_directory_path() / ("skewlab-app-args-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string flags = " deep --set N1.rotation.z=50 --policy trs --compare chain --select N2 --lesson polar --frames 1";
  const auto spaced = runApp("--scene" + flags + " --dump-state " + (dir / "spaced.json").string());
  std::string joinedFlags = "--scene=deep --set=N1.rotation.z=50 --policy=trs --compare=chain --select=N2 --lesson=polar --frames=1";
  const auto joined = runApp(joinedFlags + " --dump-state=" + (dir / "joined.json").string());
  const auto other = runApp("--scene" + flags + " --set N1.rotation.z=10 --dump-state " + (dir / "other.json").string());
  REQUIRE_MESSAGE(spaced.exitCode == 0, spaced.err);
  REQUIRE_MESSAGE(joined.exitCode == 0, joined.err);
  REQUIRE_MESSAGE(other.exitCode == 0, other.err);
  const std::string dump = readFile(dir / "spaced.json");
  CHECK(dump.find("\"trs\"") != std::string::npos);
  CHECK(dump.find("N2") != std::string::npos);
  CHECK(readFile(dir / "joined.json") == dump);
  CHECK(readFile(dir / "other.json") != dump);  // a later --set reaches the dump, so equality above means something
  std::filesystem::remove_all(dir);
}
