// `skewlab world` as a user runs it: the JSON carries core's numbers; bad input exits 2 with one line.
#include <doctest/doctest.h>

#include "run_process.hpp"
#include "test_support.hpp"

#include <skewlab/diagnostics.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include <nlohmann/json.hpp>

#include <cctype>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace skewlab;
using skewlab::test::runCommand;

namespace {

test::ProcessResult runSkewlab(const std::string& args) { return runCommand(std::string(SKEWLAB_EXE) + " " + args); }

nlohmann::json parseJson(const test::ProcessResult& r) {
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  return nlohmann::json::parse(r.out);
}

const nlohmann::json& nodeNamed(const nlohmann::json& doc, const std::string& name) {
  for (const auto& n : doc["nodes"])
    if (n["name"] == name) return n;
  FAIL("no node " << name);
  static nlohmann::json none;
  return none;
}

}  // namespace

TEST_CASE("world --json prints exactly the numbers core computes, at full float precision") {
  for (const char* mode : {"chain", "trs"}) {
    CAPTURE(mode);
    const auto doc = parseJson(runSkewlab(std::string("world --scene abc --mode ") + mode + " --json"));
    CHECK(doc["mode"] == mode);
    const Scene abc = *makePreset("abc");
    const auto world = evaluateWorld(abc.hierarchy, mode).world;
    for (NodeIndex i = 0; i < abc.hierarchy.size(); ++i) {
      const auto& n = nodeNamed(doc, abc.hierarchy[i].name);
      CHECK(n["parent"] == (abc.hierarchy[i].parent == kNoParent ? nlohmann::json(nullptr)
                                                                   : nlohmann::json(abc.hierarchy[abc.hierarchy[i].parent].name)));
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) CHECK(n["world"][r][c].get<float>() == world[i][c][r]);  // bit-exact float
      const auto d = diagnoseBasis(world[i]);
      CHECK(n["det"].get<float>() == d.det);
      CHECK(n["axis_angles_deg"]["xy"].get<float>() == d.angleXYDeg);
      CHECK(n["axis_lengths"][0].get<float>() == d.axisLengths.x);
    }
  }
}

TEST_CASE("world --json: abc's B translation is (4,2,0) in both modes, skewed under chain only") {
  const auto chain = nodeNamed(parseJson(runSkewlab("world --scene abc --mode chain --json")), "B");
  const auto trs = nodeNamed(parseJson(runSkewlab("world --scene abc --mode trs --json")), "B");
  for (const auto* b : {&chain, &trs}) {
    CHECK((*b)["world"][0][3].get<double>() == doctest::Approx(4.0));
    CHECK((*b)["world"][1][3].get<double>() == doctest::Approx(2.0));
    CHECK((*b)["world"][2][3].get<double>() == doctest::Approx(0.0));
  }
  CHECK(chain["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(126.044).epsilon(1e-5));
  CHECK(trs["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(90.0).epsilon(1e-6));
  CHECK(trs["axis_lengths"][0].get<double>() == doctest::Approx(2.0).epsilon(1e-6));
  CHECK(trs["axis_lengths"][1].get<double>() == doctest::Approx(1.0).epsilon(1e-6));
}

TEST_CASE("world --set overrides parameters") {
  const auto b = nodeNamed(parseJson(runSkewlab("world --scene abc --set B.rotation.z=0 --set A.scale=2,1,1 --json")), "B");
  CHECK(b["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(90.0));  // no rotation: no skew
  const auto u = nodeNamed(parseJson(runSkewlab("world --scene abc --set A.scale=3 --json")), "B");
  CHECK(u["axis_lengths"][0].get<double>() == doctest::Approx(3.0));  // uniform 3: a scaled rotation
  CHECK(u["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(90.0));
}

TEST_CASE("world --sweep lists every step in order") {
  const auto doc = parseJson(runSkewlab("world --scene abc --sweep B.rotation.z=0:90:7 --json"));
  REQUIRE(doc["steps"].size() == 7);
  for (int i = 0; i < 7; ++i) {
    CHECK(doc["steps"][i]["step"] == i);
    CHECK(doc["steps"][i]["value"].get<double>() == doctest::Approx(15.0 * i));
  }
  // 0 and 90 degrees map the parent's scale axes onto themselves: no skew at the ends only.
  CHECK(nodeNamed(doc["steps"][0], "B")["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(90.0));
  CHECK(nodeNamed(doc["steps"][6], "B")["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(90.0).epsilon(1e-5));
  CHECK(nodeNamed(doc["steps"][3], "B")["axis_angles_deg"]["xy"].get<double>() > 100.0);
}

TEST_CASE("world text output shows rows with translation in the last column") {
  const auto r = runSkewlab("world --scene abc --mode chain");
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("scene abc, mode chain") != std::string::npos);
  CHECK(r.out.find("B  (child of A)") != std::string::npos);
  CHECK(r.out.find("4.000000 ]") != std::string::npos);
  CHECK(r.out.find("angles xy 126.044") != std::string::npos);
}

TEST_CASE("a scene file works like a preset") {
  const auto dir = std::filesystem::temp_directory_path() / ("skewlab-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "mine.json";
  {
    std::ofstream(file) << R"({"format": "skewlab-scene", "version": 1, "name": "mine",
      "nodes": [{"name": "P", "scale": [2, 1, 1]}, {"name": "K", "parent": "P", "position": [2, 2, 0],
                 "rotation": {"euler_deg": [0, 0, 38]}}]})";
  }
  const auto doc = parseJson(runSkewlab("world --scene " + file.string() + " --json"));
  CHECK(doc["scene"] == "mine");
  CHECK(nodeNamed(doc, "K")["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(126.044).epsilon(1e-5));
  std::filesystem::remove_all(dir);
}

TEST_CASE("bad input: one line, a reason, exit 2 (usage) or 1 (bad file)") {
  struct Case {
    std::string args;
    int exitCode;
    std::string expected;
  };
  const auto dir = std::filesystem::temp_directory_path() / ("skewlab-cli-bad-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto broken = dir / "broken.json";
  std::ofstream(broken) << "{\n  \"format\": \"skewlab-scene\",\n  \"nodes\": [\n}";
  const std::vector<Case> cases{
      {"world --bogus", 2, "unknown argument \"--bogus\""},
      {"world --mode sideways", 2, "unknown mode \"sideways\" (expected chain|trs"},
      {"world --mode", 2, "--mode needs a value"},
      {"world --scene nowhere", 2, "unknown scene \"nowhere\""},
      {"world --set Z.rotation.z=3", 2, "unknown node \"Z\""},
      {"world --set B.rotation.w=3", 2, "unknown component \"w\""},
      {"world --set B.spin=3", 2, "unknown field \"spin\""},
      {"world --set B.rotation.z=abc", 2, "\"abc\" is not a number"},
      {"world --set B.rotation.z=nan", 2, "is not a number"},
      {"world --set B.rotation.z=1e999", 2, "out of range"},
      {"world --set B.position=1,2", 2, "takes 3 values, got 2"},
      {"world --set B.shape.width=0", 2, "a shape size must be > 0"},
      {"world --set B.rotation.z", 2, "expected NODE.FIELD=VALUE"},
      {"world --sweep B.rotation=0:90:5", 2, "name one component"},
      {"world --sweep B.rotation.z=0:90", 2, "expected FROM:TO:STEPS"},
      {"world --sweep B.rotation.z=0:90:0", 2, "out of range"},
      {"frobnicate", 2, "unknown command \"frobnicate\""},
      {"world --bogus=3", 2, "unknown argument \"--bogus=3\""},
      {"world stray", 2, "unknown argument \"stray\""},
      {"world --json=yes", 2, "--json takes no value"},
      {"world --mode=sideways", 2, "unknown mode \"sideways\""},
      {"world --set", 2, "--set needs a value"},
      {"policies --bogus", 2, "unknown argument \"--bogus\""},
      {"policies --scene", 2, "--scene needs a value"},
      {"policies --scene=nowhere", 2, "unknown scene \"nowhere\""},
      {"world --scene " + broken.string(), 1, broken.string() + ":4:1: invalid JSON"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const auto r = runSkewlab(c.args);
    CHECK(r.exitCode == c.exitCode);
    CHECK(r.out.empty());
    CHECK_MESSAGE(r.err.find(c.expected) != std::string::npos, r.err);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  std::filesystem::remove_all(dir);
}

namespace {
// The flags a subcommand's parser matches, read from its source files: every "--flag" string
// literal there (the parsers define or match flags as whole literals: parser.addFlag("--json", ...),
// cursor.option("--fps")), and the shared scene flags its addSceneOptions call names
// (kSceneFlag -> --scene, ...; defined once in app/cli/scene_options.cpp). Help text mentions flags
// inside longer literals, so this is what the parser takes, not what --help says.
std::set<std::string> parserFlags(const std::vector<std::string>& files) {
  std::set<std::string> flags;
  const auto flagChar = [](char c) { return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-'; };
  for (const std::string& file : files) {
    std::ifstream in(std::string(SKEWLAB_SOURCE_DIR) + "/" + file);
    REQUIRE_MESSAGE(in.good(), "cannot read " << file);
    const std::string source((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at = source.find("\"--"); at != std::string::npos; at = source.find("\"--", at + 1)) {
      std::size_t end = at + 3;
      while (end < source.size() && flagChar(source[end])) ++end;
      if (end > at + 3 && end < source.size() && source[end] == '"') flags.insert(source.substr(at + 1, end - at - 1));
    }
    for (std::size_t at = source.find("addSceneOptions("); at != std::string::npos; at = source.find("addSceneOptions(", at + 1)) {
      const std::string call = source.substr(at, source.find(')', at) - at);
      for (const auto& [bit, flag] : std::map<std::string, std::string>{
               {"kSceneFlag", "--scene"}, {"kModeFlag", "--mode"}, {"kSetFlag", "--set"}, {"kSweepFlag", "--sweep"}})
        if (call.find(bit) != std::string::npos) flags.insert(flag);
    }
  }
  return flags;
}

// `flag` as a whole word of `text` ("--out" is not found in "--output").
bool mentions(const std::string& text, const std::string& flag) {
  for (std::size_t at = text.find(flag); at != std::string::npos; at = text.find(flag, at + 1)) {
    const std::size_t end = at + flag.size();
    const bool wordEnd = end == text.size() || !(std::islower(static_cast<unsigned char>(text[end])) ||
                                                 std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '-');
    if (wordEnd) return true;
  }
  return false;
}
}  // namespace

TEST_CASE("help texts list every flag") {
  // Each subcommand's parser source (its one cli::Parser).
  const std::map<std::string, std::vector<std::string>> parsers{
      {"world", {"app/cli/world_command.cpp"}},
      {"policies", {"app/cli/policies_command.cpp"}},
      {"decompose", {"app/cli/decompose_command.cpp"}},
      {"inspect", {"app/cli/inspect_command.cpp"}},
      {"render", {"app/headless/render_command.cpp"}},
      {"app", {"app/gui/app_command.cpp"}},
  };
  const auto top = runSkewlab("--help");
  REQUIRE(top.exitCode == 0);
  // Every subcommand the top help lists ("  NAME  summary" under "commands:") has its parser here.
  std::istringstream lines(top.out.substr(top.out.find("commands:")));
  std::string line;
  std::getline(lines, line);
  int listed = 0;
  while (std::getline(lines, line) && !line.empty()) {
    std::istringstream words(line);
    std::string name;
    words >> name;
    CAPTURE(line);
    CHECK(parsers.count(name) == 1);
    ++listed;
  }
  CHECK(listed == static_cast<int>(parsers.size()));
  for (const auto& [command, files] : parsers) {
    const std::string name = command;  // not the structured binding: CAPTURE cannot capture one in clang 14
    CAPTURE(name);
    const auto help = runSkewlab(name + " --help");
    REQUIRE(help.exitCode == 0);
    CHECK(mentions(top.out, name));
    const std::set<std::string> flags = parserFlags(files);
    CHECK(flags.size() > 1);
    for (const std::string& flag : flags) {
      if (flag == "--help") continue;
      CHECK_MESSAGE(mentions(help.out, flag), name << " --help does not list " << flag);
    }
  }
  const auto world = runSkewlab("world --help");
  for (const auto& p : policyCatalog()) CHECK(world.out.find(std::string(p.name)) != std::string::npos);
}

TEST_CASE("world: --flag=value and --flag value give the same output, a repeated single flag keeps the last") {
  const auto spaced = runSkewlab("world --json --scene deep --mode trs --set N1.rotation.z=50 --set N0.scale=2,1,1 --sweep N3.position.x=0:1:3");
  const auto joined = runSkewlab("world --json --scene=deep --mode=trs --set=N1.rotation.z=50 --set=N0.scale=2,1,1 --sweep=N3.position.x=0:1:3");
  REQUIRE_MESSAGE(spaced.exitCode == 0, spaced.err);
  CHECK(joined.exitCode == 0);
  CHECK(joined.out == spaced.out);
  const auto last = runSkewlab("world --json --mode chain --scene abc --mode=trs --scene deep --set N1.rotation.z=50 --set N0.scale=2,1,1 --sweep N3.position.x=0:1:3");
  CHECK(last.out == spaced.out);
  const auto chain = runSkewlab("world --json --scene deep --mode chain --set N1.rotation.z=50 --set N0.scale=2,1,1 --sweep N3.position.x=0:1:3");
  CHECK(chain.out != spaced.out);  // the mode reaches the output, so the equalities above mean something
}

TEST_CASE("help: usage line, the command's prose, one line per flag from its definition") {
  for (const char* command : {"world", "policies", "decompose", "app"}) {
    const std::string name = command;
    CAPTURE(name);
    const auto help = runSkewlab(name + " --help");
    REQUIRE(help.exitCode == 0);
    CHECK(help.err.empty());
    CHECK(help.out.rfind("usage: skewlab " + name + " [OPTIONS]", 0) == 0);
    CHECK(help.out.find("-h,--help") != std::string::npos);
    CHECK(runSkewlab(name + " --bogus -h").out == help.out);  // help wins over a bad argument
  }
  CHECK(runSkewlab("world --help").out.find("--scene S") != std::string::npos);
  CHECK(runSkewlab("decompose --help").out.find("MATRIX") != std::string::npos);
}

TEST_CASE("world --sweep: decompose swaps B's long side past 45 deg, decompose-temporal does not") {
  // chain: X = diag(2,1,1) Rz(t) = Q S with Q = Rz(t), S = Rz(-t) diag(2,1,1) Rz(t). Identity snuggle
  // picks U = Rz(-t), k = (2,1,1) while t < 45 and U = Rz(90 - t), k = (1,2,1) past it, so the shear-free
  // rebuild R diag(k) has axis lengths (2,1) and then (1,2). The temporal policy keeps following its
  // previous U and stays at (2,1) like trs. Step i is i degrees.
  const auto decompose = parseJson(runSkewlab("world --scene abc --mode decompose --sweep B.rotation.z=0:90:91 --json"));
  const auto temporal = parseJson(runSkewlab("world --scene abc --mode decompose-temporal --sweep B.rotation.z=0:90:91 --json"));
  const auto trs = parseJson(runSkewlab("world --scene abc --mode trs --sweep B.rotation.z=0:90:91 --json"));
  for (int i = 0; i <= 90; ++i) {
    CAPTURE(i);
    const auto& d = nodeNamed(decompose["steps"][i], "B");
    const auto& t = nodeNamed(temporal["steps"][i], "B");
    const auto& r = nodeNamed(trs["steps"][i], "B");
    CHECK(t["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(90.0).epsilon(1e-5));
    CHECK(d["axis_angles_deg"]["xy"].get<double>() == doctest::Approx(90.0).epsilon(1e-5));
    // temporal == trs at every step (float noise only: 1e-5 relative)
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 4; ++col)
        CHECK(t["world"][row][col].get<double>() == doctest::Approx(r["world"][row][col].get<double>()).epsilon(1e-5).scale(1));
    if (i == 45) continue;  // an exact tie between two candidates; either is correct
    const double longSide = i < 45 ? 2.0 : 1.0;
    CHECK(d["axis_lengths"][0].get<double>() == doctest::Approx(longSide).epsilon(1e-5));
    CHECK(d["axis_lengths"][1].get<double>() == doctest::Approx(3.0 - longSide).epsilon(1e-5));
    CHECK(d["world"][0][3].get<double>() == doctest::Approx(4.0));
  }
}
