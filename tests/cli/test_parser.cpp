// cli::Parser (app/cli/parser.hpp) as a library, without a process: both spellings of a value, our
// messages where CLI11 would print its own, repeatable and single flags, help, the rules between
// flags. The commands' own rows (world, decompose, app) are in the other files of tests/cli and tests/gui.
#include <doctest/doctest.h>

#include "cli/args.hpp"
#include "cli/parser.hpp"

#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace skewlab::cli;

namespace {

// One parser with a flag of each kind, as a command defines them.
struct Fixture {
  std::optional<std::string> scene;
  std::vector<std::string> sets;
  bool json = false;
  int frames = 0;
  std::optional<std::string> matrix;
  Parser parser{"skewlab test", "What the command does.", "The footer."};
  CLI::Option* sceneOption = parser.addText("--scene", scene, "the scene", "S");
  CLI::Option* setOption = parser.addRepeated("--set", sets, "an edit; repeatable", "P=V");
  CLI::Option* jsonOption = parser.addFlag("--json", json, "machine-readable output");
  CLI::Option* framesOption = parser.addInteger("--frames", frames, 1, 1000, "how many frames");
};

// The UsageError message parse() throws, or "" when it accepts the arguments.
std::string parseError(Parser& parser, std::vector<std::string> args) {
  try {
    (void)parser.parse(std::move(args));
  } catch (const UsageError& e) {
    return e.what();
  }
  return {};
}

std::string parseError(std::vector<std::string> args) {
  Fixture f;
  return parseError(f.parser, std::move(args));
}

}  // namespace

TEST_CASE("parser: --flag=value and --flag value give the same values") {
  Fixture spaced, joined;
  REQUIRE(spaced.parser.parse({"--scene", "deep", "--set", "B.rotation.z=50", "--frames", "7", "--set", "A.scale=2"}));
  REQUIRE(joined.parser.parse({"--scene=deep", "--set=B.rotation.z=50", "--frames=7", "--set=A.scale=2"}));
  for (const Fixture* f : {&spaced, &joined}) {
    CHECK(f->scene == "deep");
    CHECK(f->frames == 7);
    CHECK(f->sets == std::vector<std::string>{"B.rotation.z=50", "A.scale=2"});  // '=' after the first kept
  }
  Fixture negative;  // a value that starts with '-' is still the flag's value
  REQUIRE(negative.parser.parse({"--set", "-1", "--scene", "-x"}));
  CHECK(negative.sets == std::vector<std::string>{"-1"});
  CHECK(negative.scene == "-x");
}

TEST_CASE("parser: a single flag given twice keeps the last, a repeatable one keeps every value, one each") {
  Fixture f;
  REQUIRE(f.parser.parse({"--scene", "abc", "--set", "a=1", "--scene=deep", "--json", "--json"}));
  CHECK(f.scene == "deep");
  CHECK(f.json);
  CHECK(f.sets == std::vector<std::string>{"a=1"});
  CHECK(parseError({"--set", "a=1", "b=2"}) == "unknown argument \"b=2\"");  // one value per --set
  Fixture none;
  REQUIRE(none.parser.parse({}));
  CHECK_FALSE(none.scene);
  CHECK(none.sets.empty());
  CHECK_FALSE(given(none.sceneOption));
  CHECK(given(f.sceneOption));
}

TEST_CASE("parser: what CLI11 refuses is a UsageError in our words") {
  CHECK(parseError({"--foo"}) == "unknown argument \"--foo\"");
  CHECK(parseError({"--json", "--foo=3"}) == "unknown argument \"--foo=3\"");
  CHECK(parseError({"-x"}) == "unknown argument \"-x\"");
  CHECK(parseError({"stray"}) == "unknown argument \"stray\"");
  CHECK(parseError({"--sce", "abc"}) == "unknown argument \"--sce\"");  // no abbreviations
  CHECK(parseError({"--scene"}) == "--scene needs a value");
  CHECK(parseError({"--json", "--frames"}) == "--frames needs a value");
  CHECK(parseError({"--json=1"}) == "--json takes no value");
  CHECK(parseError({"--", "--json"}) == "unknown argument \"--json\"");  // after "--" nothing is a flag
}

TEST_CASE("parser: integers go through parseInteger, whose messages name the flag") {
  CHECK(parseError({"--frames", "2x"}) == "--frames: \"2x\" is not an integer");
  CHECK(parseError({"--frames=0"}) == "--frames: 0 is out of range [1, 1000]");
  CHECK(parseError({"--frames", ""}) == "--frames: \"\" is not an integer");
  // In command-line order: the first bad value is the one reported.
  Fixture f;
  f.parser.addInteger("--step", f.frames, 1, 3, "a step");
  CHECK(parseError(f.parser, {"--step", "9", "--frames", "x"}) == "--step: 9 is out of range [1, 3]");
}

TEST_CASE("parser: a value read by the command's own parser reports its own message") {
  Fixture f;
  std::string mode;
  f.parser.addValue("--mode", [&](const std::string& v) {
    if (v != "chain") throw UsageError("unknown mode \"" + v + "\"");
    mode = v;
  }, "the mode", "M");
  CHECK(parseError(f.parser, {"--mode=sideways"}) == "unknown mode \"sideways\"");
  Fixture g;
  std::optional<ImageSize> size;
  g.parser.addValue("--size", [&](const std::string& v) { size = parseImageSize(v, "--size"); }, "WxH", "WxH");
  CHECK(parseError(g.parser, {"--size", "12"}) == "--size \"12\": expected WxH, e.g. 1280x720");
  REQUIRE(g.parser.parse({"--size=640x480"}));
  CHECK(size->width == 640);
}

TEST_CASE("parser: one positional, and values starting with '-' and a digit or '.' are values") {
  for (const char* text : {"1 0 0; 0 1 0; 0 0 1", "-1 0 0; 0 1 0; 0 0 1", "-.5 0 0; 0 1 0; 0 0 1"}) {
    const std::string matrix = text;
    CAPTURE(matrix);
    Fixture f;
    f.parser.addPositional("MATRIX", f.matrix, "the matrix", "more than one matrix given");
    REQUIRE(f.parser.parse({"--json", matrix}));
    CHECK(f.matrix == matrix);
    CHECK(f.json);
  }
  Fixture two;
  two.parser.addPositional("MATRIX", two.matrix, "the matrix", "more than one matrix given");
  CHECK(parseError(two.parser, {"1 0 0; 0 1 0; 0 0 1", "-.5 0 0; 0 1 0; 0 0 1"}) == "more than one matrix given");
  Fixture flag;
  flag.parser.addPositional("MATRIX", flag.matrix, "the matrix", "more than one matrix given");
  CHECK(parseError(flag.parser, {"--frob", "1 0 0; 0 1 0; 0 0 1"}) == "unknown argument \"--frob\"");
}

TEST_CASE("parser: -h and --help print the generated help on stdout, whatever else is given") {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--help"}, {"-h"}, {"--frames", "0", "--bogus", "--help"}}) {
    Fixture f;
    std::ostringstream captured;
    std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
    const bool carryOn = f.parser.parse(args);
    std::cout.rdbuf(old);
    CHECK_FALSE(carryOn);
    const std::string help = captured.str();
    CHECK(help == f.parser.help());
    CHECK(help.rfind("usage: skewlab test [OPTIONS]\n", 0) == 0);  // the usage line first
    CHECK(help.find("What the command does.") < help.find("--scene S"));
    for (const char* flag : {"-h,--help", "--scene S", "--set P=V", "--json", "--frames N", "how many frames"})
      CHECK_MESSAGE(help.find(flag) != std::string::npos, flag);
    CHECK(help.find("The footer.") > help.find("--frames N"));
  }
  Fixture f;
  CHECK(parseError(f.parser, {"--", "--help"}) == "unknown argument \"--help\"");  // after "--" it is no flag
}

TEST_CASE("parser: rules between flags, with their default messages") {
  Fixture f;
  REQUIRE(f.parser.parse({"--scene", "abc", "--json"}));
  CHECK_NOTHROW(atMostOne({f.sceneOption, f.framesOption}));
  CHECK_THROWS_WITH_AS(atMostOne({f.framesOption, f.sceneOption, f.jsonOption}), "--scene and --json cannot be combined", UsageError);
  CHECK_THROWS_WITH_AS(atMostOne({f.sceneOption, f.jsonOption}, "no"), "no", UsageError);
  CHECK_NOTHROW(oneOf({f.framesOption, f.jsonOption}));
  CHECK_THROWS_WITH_AS(oneOf({f.framesOption, f.setOption}), "give one of --frames or --set", UsageError);
  CHECK_THROWS_WITH_AS(oneOf({f.framesOption, f.setOption, f.framesOption}), "give one of --frames, --set or --frames", UsageError);
  CHECK_NOTHROW(needs(f.sceneOption, {f.framesOption, f.jsonOption}));
  CHECK_NOTHROW(needs(f.framesOption, {f.setOption}));  // not given: nothing needed
  CHECK_THROWS_WITH_AS(needs(f.jsonOption, {f.framesOption}), "--json needs --frames", UsageError);
  CHECK_THROWS_WITH_AS(needs(f.jsonOption, {f.framesOption, f.setOption}, "--json wants frames"), "--json wants frames", UsageError);
}
