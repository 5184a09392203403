// glTF files into skewlab (core/io/gltf) and `skewlab inspect`, on files the tests write: the
// hierarchy as the file gives it, glTF's chain against core's chain policy (two routes), matrix
// nodes, UTF-8 and repeated names, one-line errors for broken files, and inspect's table, JSON and
// lint exit code.
#include <doctest/doctest.h>

#include "run_process.hpp"

#include <skewlab/diagnostics.hpp>
#include <skewlab/io/gltf/gltf_file.hpp>
#include <skewlab/policy.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

using namespace skewlab;

namespace {

std::filesystem::path scratch() {
  const auto dir = std::filesystem::temp_directory_path() / ("skewlab-gltf-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write(const std::string& name, const std::string& bytes) {
  const auto path = scratch() / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The text's abc rig: A scaled (2, 1, 1), B rotated 38° about z under it, C under B.
const std::string kAbc = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
  "nodes":[{"name":"A","scale":[2,1,1],"children":[1]},
           {"name":"B","translation":[2,2,0],"rotation":[0,0,0.3255681544571567,0.9455185755993168],"children":[2]},
           {"name":"C","translation":[1,0,0]}]})";

std::string withNodes(const std::string& nodes) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes + "}";
}

// A .glb: the 12-byte header and one JSON chunk (padded with spaces to 4 bytes).
std::string glb(std::string json) {
  while (json.size() % 4 != 0) json += ' ';
  const auto u32 = [](std::uint32_t v) { return std::string{char(v & 0xFF), char((v >> 8) & 0xFF), char((v >> 16) & 0xFF), char(v >> 24)}; };
  return "glTF" + u32(2) + u32(static_cast<std::uint32_t>(12 + 8 + json.size())) + u32(static_cast<std::uint32_t>(json.size())) +
         "JSON" + json;
}

skewlab::test::ProcessResult inspect(const std::string& args) { return skewlab::test::runCommand(std::string(SKEWLAB_EXE) + " inspect " + args); }

}  // namespace

TEST_CASE("the hierarchy as the file gives it, parents first, and glTF's chain equals core's chain policy") {
  const io::GltfLoadResult r = io::loadGltfFile(write("abc.gltf", kAbc));
  REQUIRE_MESSAGE(r.file, r.error);
  const Hierarchy& h = r.file->scene.hierarchy;
  REQUIRE(h.size() == 3);
  CHECK(h[0].name == "A");
  CHECK(h[1].parent == 0);
  CHECK(h[2].parent == 1);
  CHECK(r.file->scene.policy == "chain");
  // Route 1: the file's local matrices multiplied in double. Route 2: core's chain policy on the
  // hierarchy's float TRS. Three levels of float products: each entry within 64 float eps of the
  // double chain's largest entry (a product of three 4x4s accumulates at most ~12 roundings per entry,
  // times the entries' magnitudes of up to ~4; 64 covers that with room).
  const std::vector<Mat4<double>> chain = io::gltfChainWorlds(*r.file);
  const WorldMatrices<float> policy = evaluateWorld(h, "chain");
  for (NodeIndex i = 0; i < h.size(); ++i)
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 4; ++row)
        CHECK(std::abs(chain[i][c][row] - double(policy.world[i][c][row])) <= 64 * std::numeric_limits<float>::epsilon() * 4.0);
  // B's world axes under the chain: x = (2 cos 38°, sin 38°), y = (-2 sin 38°, cos 38°), the angle
  // between them by hand against diagnoseBasis (1e-9°: both in double, a few roundings of acos).
  const double t = 38.0 * std::acos(-1.0) / 180.0;
  const double dot = -4.0 * std::cos(t) * std::sin(t) + std::sin(t) * std::cos(t);
  const double expected = std::acos(dot / (std::hypot(2 * std::cos(t), std::sin(t)) * std::hypot(2 * std::sin(t), std::cos(t)))) * 180.0 / std::acos(-1.0);
  CHECK(std::abs(diagnoseBasis(chain[1]).angleXYDeg - expected) < 1e-9);
  CHECK(std::abs(expected - 126.0442) < 1e-4);
}

TEST_CASE("a matrix node keeps its matrix, its shear is reported, not silently dropped") {
  // x = (1, 0, 0), y = (0.5, 1, 0): a 26.57° shear no TRS can hold.
  const std::string nodes = R"([{"name":"S","matrix":[1,0,0,0, 0.5,1,0,0, 0,0,1,0, 3,4,5,1]}])";
  const io::GltfLoadResult r = io::loadGltfFile(write("shear.gltf", withNodes(nodes)));
  REQUIRE_MESSAGE(r.file, r.error);
  const io::GltfNode& n = r.file->nodes[0];
  CHECK(n.fromMatrix);
  CHECK(n.local[1][0] == 0.5);  // column-major, as glTF writes it
  CHECK(n.local[3][2] == 5.0);
  CHECK(n.shearDropped > 0.1);
  CHECK(std::abs(diagnoseBasis(io::gltfChainWorlds(*r.file)[0]).angleXYDeg - 63.4349) < 1e-3);
  // A matrix without shear: nothing dropped (to double round-off: 16 eps covers the decomposition's
  // few products on entries of magnitude 2).
  const std::string plain = R"([{"name":"P","matrix":[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}])";
  const io::GltfLoadResult p = io::loadGltfFile(write("plain.gltf", withNodes(plain)));
  REQUIRE_MESSAGE(p.file, p.error);
  CHECK(p.file->nodes[0].shearDropped <= 16 * std::numeric_limits<double>::epsilon());
}

TEST_CASE("names in UTF-8, empty ones and repeats stay apart, .glb reads like .gltf") {
  const std::string nodes = R"([{"name":"骨盆","children":[1,2]},{"name":"臂"},{"name":"臂"},{}])";
  const io::GltfLoadResult r = io::loadGltfFile(write("names.glb", glb(withNodes(nodes))));
  REQUIRE_MESSAGE(r.file, r.error);
  const Hierarchy& h = r.file->scene.hierarchy;
  REQUIRE(h.size() == 4);
  CHECK(h[0].name == "骨盆");
  CHECK(h[1].name == "臂");
  CHECK(h[2].name == "臂#2");
  CHECK(h[3].name == "node 3");
  CHECK(r.file->nodes[2].gltfName == "臂");
}

TEST_CASE("broken files are one line naming the file and what is wrong, never a crash") {
  struct Case {
    std::string name, bytes, expected;
  };
  const std::string full = glb(kAbc);
  const std::vector<Case> cases{
      {"truncated.glb", full.substr(0, full.size() / 2), "not a readable glTF file"},
      {"cycle.gltf", withNodes(R"([{"name":"R","children":[1]},{"name":"X","children":[2]},{"name":"Y","children":[1]}])"), "two parents"},
      {"loop.gltf", withNodes(R"([{"name":"X","children":[1]},{"name":"Y","children":[0]}])"), "cycle"},
      {"self.gltf", withNodes(R"([{"name":"X","children":[0]}])"), "its own child"},
      {"range.gltf", withNodes(R"([{"name":"X","children":[7]}])"), "has child 7, but the file has 1 nodes"},
      {"matrix.gltf", withNodes(R"([{"name":"X","matrix":[1,0,0]}])"), "not 16"},
      {"buffer.gltf", R"({"asset":{"version":"2.0"},"buffers":[{"uri":"missing.bin","byteLength":12}],"nodes":[{"name":"X"}]})", "not a readable glTF file"},
      {"json.gltf", "{ this is not json", "not a readable glTF file"},
      {"empty.gltf", "", "not a readable glTF file"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const auto path = write(c.name, c.bytes);
    const io::GltfLoadResult r = io::loadGltfFile(path);
    CHECK_FALSE(r.file);
    CHECK_MESSAGE(r.error.find(c.expected) != std::string::npos, r.error);
    CHECK(r.error.find(path.string()) == 0);
    CHECK(r.error.find('\n') == std::string::npos);
    // The command says the same in one line and exits 1.
    const auto cli = inspect(path.string());
    CHECK(cli.exitCode == 1);
    CHECK_MESSAGE(cli.err.find(c.expected) != std::string::npos, cli.err);
    CHECK(std::count(cli.err.begin(), cli.err.end(), '\n') == 1);
  }
  CHECK_FALSE(io::loadGltfFile(scratch() / "nowhere.gltf").file);
}

TEST_CASE("inspect: the table names who shears and why, --json has world --json's node fields, --max-skew exits 3") {
  const auto path = write("abc-inspect.gltf", kAbc).string();
  const auto table = inspect(path);
  REQUIRE_MESSAGE(table.exitCode == 0, table.err);
  CHECK(table.out.find("B shears by 36.04 deg: its rotation (38.00 deg about (0.000, 0.000, 1.000)) under A's non-uniform scale (2.000, 1.000, 1.000)") !=
        std::string::npos);
  CHECK(table.out.find("C shears by 36.04 deg: it inherits B's shear") != std::string::npos);
  CHECK(table.out.find("A shears") == std::string::npos);

  const auto j = inspect(path + " --json --policy maya-ssc");
  REQUIRE_MESSAGE(j.exitCode == 0, j.err);
  const nlohmann::json out = nlohmann::json::parse(j.out);
  CHECK(out.at("policy") == "maya-ssc");
  CHECK(out.at("shearing") == nlohmann::json::array({"B", "C"}));
  const nlohmann::json& b = out.at("nodes").at(1);
  for (const char* field : {"name", "parent", "world", "det", "axis_angles_deg", "skew_deg"}) CHECK_MESSAGE(b.contains(field), field);
  CHECK(b.at("parent") == "A");
  CHECK(std::abs(b.at("axis_angles_deg").at("xy").get<double>() - 126.0442) < 1e-4);
  // Under maya-ssc the parent's scale does not reach B: its axes are square again (core's policy).
  CHECK(std::abs(b.at("maya-ssc").at("axis_angles_deg").at("xy").get<double>() - 90.0) < 1e-3);

  CHECK(inspect(path + " --max-skew 40").exitCode == 0);
  const auto lint = inspect(path + " --max-skew 10");
  CHECK(lint.exitCode == 3);
  CHECK(lint.err.find("above --max-skew") != std::string::npos);
  CHECK(inspect(path + " --max-skew -1").exitCode == 2);
  CHECK(inspect("").exitCode == 2);
  CHECK(inspect(path + " --policy nope").exitCode == 2);
}
