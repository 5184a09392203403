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
#include <cstring>
#include <functional>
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

namespace {

// A glTF file with one embedded buffer (a base64 data URI) that holds every accessor's floats.
struct AnimatedFile {
  std::vector<float> data;
  nlohmann::json accessors = nlohmann::json::array(), views = nlohmann::json::array();

  /// A float accessor of glTF type `type` ("SCALAR", "VEC3", "VEC4") over `v`; returns its index.
  int add(const std::vector<float>& v, const std::string& type) {
    const std::size_t width = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : 4;
    views.push_back({{"buffer", 0}, {"byteOffset", data.size() * 4}, {"byteLength", v.size() * 4}});
    data.insert(data.end(), v.begin(), v.end());
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", 5126}, {"count", v.size() / width}, {"type", type}});
    return static_cast<int>(accessors.size()) - 1;
  }

  std::string text(const nlohmann::json& nodes, const nlohmann::json& animations) const {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string bytes(data.size() * 4, '\0');
    std::memcpy(bytes.data(), data.data(), bytes.size());
    std::string b64;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
      const std::uint32_t n = std::uint32_t(std::uint8_t(bytes[i])) << 16 |
                              (i + 1 < bytes.size() ? std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 : 0u) |
                              (i + 2 < bytes.size() ? std::uint32_t(std::uint8_t(bytes[i + 2])) : 0u);
      b64 += digits[n >> 18 & 63];
      b64 += digits[n >> 12 & 63];
      b64 += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
      b64 += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    nlohmann::json f{{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", nodes},
                     {"buffers", {{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + b64}}}},
                     {"bufferViews", views}, {"accessors", accessors}, {"animations", animations}};
    return f.dump();
  }
};

nlohmann::json channel(int sampler, int node, const char* path) { return {{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}}; }
nlohmann::json sampler(int input, int output, const char* interpolation) {
  return {{"input", input}, {"output", output}, {"interpolation", interpolation}};
}

// The rig: A's scale grows from (1, 1, 1) at t = 0 to (3, 1, 1) at t = 2 (LINEAR), B sits under it
// rotated 45° about z, C under B steps from x = 1 to x = 5 at t = 1 (STEP). A second animation
// "turn" rotates C from identity to 90° about z over [0, 1] (LINEAR: slerp) and moves A along a
// cubic spline with zero tangents from x = 0 to x = 1 over [0, 1].
const nlohmann::json kRigNodes = nlohmann::json::parse(R"([
  {"name":"A","children":[1]},
  {"name":"B","translation":[2,0,0],"rotation":[0,0,0.3826834323650898,0.9238795325112867],"children":[2]},
  {"name":"C","translation":[1,0,0]}])");

std::string rigFile() {
  AnimatedFile f;
  const int t02 = f.add({0, 2}, "SCALAR");
  const int scale = f.add({1, 1, 1, 3, 1, 1}, "VEC3");
  const int t01 = f.add({0, 1}, "SCALAR");
  const int step = f.add({1, 0, 0, 5, 0, 0}, "VEC3");
  const float h = 0.70710678f;
  const int turn = f.add({0, 0, 0, 1, 0, 0, h, h}, "VEC4");
  const int spline = f.add({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3");  // in, value, out per key
  const nlohmann::json animations = {
      {{"name", "grow"},
       {"samplers", {sampler(t02, scale, "LINEAR"), sampler(t01, step, "STEP")}},
       {"channels", {channel(0, 0, "scale"), channel(1, 2, "translation")}}},
      {{"name", "turn"},
       {"samplers", {sampler(t01, turn, "LINEAR"), sampler(t01, spline, "CUBICSPLINE")}},
       {"channels", {channel(0, 2, "rotation"), channel(1, 0, "translation")}}}};
  return f.text(kRigNodes, animations);
}

}  // namespace

TEST_CASE("animations: LINEAR, STEP and CUBICSPLINE samplers give the glTF spec's values, clamped outside the keys") {
  const io::GltfLoadResult r = io::loadGltfFile(write("rig.gltf", rigFile()));
  REQUIRE_MESSAGE(r.file, r.error);
  const io::GltfFile& f = *r.file;
  REQUIRE(f.animations.size() == 2);
  const io::GltfAnimation& grow = f.animations[0];
  const io::GltfAnimation& turn = f.animations[1];
  CHECK(grow.name == "grow");
  CHECK(grow.start == 0.0);
  CHECK(grow.end == 2.0);
  REQUIRE(grow.channels.size() == 2);
  CHECK(grow.channels[0].node == 0);
  CHECK(grow.channels[0].path == io::GltfPath::scale);
  CHECK(grow.channels[1].interpolation == io::GltfInterpolation::step);
  // Invariant first: at a key time every sampler gives the key's value exactly.
  CHECK(io::sampleGltfPose(f, grow, 0.0).trs[0].scale == Vec3<double>(1, 1, 1));
  CHECK(io::sampleGltfPose(f, grow, 2.0).trs[0].scale == Vec3<double>(3, 1, 1));
  CHECK(io::sampleGltfPose(f, grow, 1.0).trs[2].position == Vec3<double>(5, 0, 0));
  // LINEAR between keys; before the first and after the last key the end values hold. The keys are
  // small integers, so these are exact in double.
  CHECK(io::sampleGltfPose(f, grow, 1.0).trs[0].scale == Vec3<double>(2, 1, 1));
  CHECK(io::sampleGltfPose(f, grow, 0.5).trs[0].scale == Vec3<double>(1.5, 1, 1));
  CHECK(io::sampleGltfPose(f, grow, -1.0).trs[0].scale == Vec3<double>(1, 1, 1));
  CHECK(io::sampleGltfPose(f, grow, 9.0).trs[0].scale == Vec3<double>(3, 1, 1));
  // STEP holds key 0 until key 1's time.
  CHECK(io::sampleGltfPose(f, grow, 0.999).trs[2].position == Vec3<double>(1, 0, 0));
  // The channels of another animation are not applied: B's and C's rest TRS stay.
  CHECK(io::sampleGltfPose(f, grow, 1.0).trs[2].rotation == Quat<double>(1, 0, 0, 0));

  // Slerp halfway from identity to 90° about z is 45° about z. The 90° key is stored as float
  // (each component within half a float ulp of 1/sqrt 2) and normalised before slerp: 4 float eps
  // covers that rounding carried through slerp's few products.
  const Quat<double> q = io::sampleGltfPose(f, turn, 0.5).trs[2].rotation;
  const double c = std::cos(std::acos(-1.0) / 8), s = std::sin(std::acos(-1.0) / 8);
  const double tol = 4 * std::numeric_limits<float>::epsilon();
  CHECK(std::abs(q.w - c) <= tol);
  CHECK(std::abs(q.z - s) <= tol);
  CHECK(std::abs(q.x) <= tol);
  CHECK(std::abs(glm::length(q) - 1.0) <= 4 * std::numeric_limits<double>::epsilon());
  // The cubic spline with zero tangents from 0 to 1 is 3s^2 - 2s^3: 0.15625 at s = 1/4 and 0.5 at
  // s = 1/2 (exact in double), and its key values at the keys.
  CHECK(io::sampleGltfPose(f, turn, 0.25).trs[0].position.x == 0.15625);
  CHECK(io::sampleGltfPose(f, turn, 0.5).trs[0].position.x == 0.5);
  CHECK(io::sampleGltfPose(f, turn, 1.0).trs[0].position.x == 1.0);
}

TEST_CASE("animations: a pose's glTF chain equals core's chain policy on the pose's scene (two routes)") {
  const io::GltfLoadResult r = io::loadGltfFile(write("rig-routes.gltf", rigFile()));
  REQUIRE_MESSAGE(r.file, r.error);
  for (double t : {0.0, 0.3, 1.3, 2.0}) {
    CAPTURE(t);
    const io::GltfPose pose = io::sampleGltfPose(*r.file, r.file->animations[0], t);
    const std::vector<Mat4<double>> chain = io::gltfChainWorlds(*r.file, pose.locals);
    const Scene scene = io::gltfPoseScene(*r.file, pose);
    const WorldMatrices<float> policy = evaluateWorld(scene.hierarchy, "chain");
    // As in the rest-pose test: three levels of float products, entries up to ~4: 64 float eps * 4.
    for (NodeIndex i = 0; i < scene.hierarchy.size(); ++i)
      for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
          CHECK(std::abs(chain[i][col][row] - double(policy.world[i][col][row])) <= 64 * std::numeric_limits<float>::epsilon() * 4.0);
  }
}

TEST_CASE("inspect --at and --sample: the pose at a time, and when each node's skew is largest") {
  const auto path = write("rig-inspect.gltf", rigFile()).string();
  // At t = 1 A's scale is (2, 1, 1): B's axes (2c, s) and (-2s, c) for 45° meet at
  // acos(-1.5 / 2.5) = 126.87°, a skew of 36.87°.
  const auto at = inspect(path + " --at 1");
  REQUIRE_MESSAGE(at.exitCode == 0, at.err);
  CHECK(at.out.find("at t = 1.000 s of animation \"grow\"") != std::string::npos);
  CHECK(at.out.find("B shears by 36.87 deg: its rotation (45.00 deg about (0.000, 0.000, 1.000)) under A's non-uniform scale (2.000, 1.000, 1.000)") !=
        std::string::npos);
  // At rest (no --at) A's scale is the node's own (1, 1, 1): nothing shears, and the note says so.
  const auto rest = inspect(path);
  REQUIRE_MESSAGE(rest.exitCode == 0, rest.err);
  CHECK(rest.out.find("no node shears") != std::string::npos);
  CHECK(rest.out.find("--at T or --sample N") != std::string::npos);

  // Sampled at 5 times over [0, 2]: B's skew is largest at t = 2, scale (3, 1, 1):
  // acos(-4 / 5) = 143.13°, a skew of 53.13°; under trs it never shears.
  const auto sampled = inspect(path + " --sample 5 --json");
  REQUIRE_MESSAGE(sampled.exitCode == 0, sampled.err);
  const nlohmann::json out = nlohmann::json::parse(sampled.out);
  CHECK(out.at("animation") == "grow");
  CHECK(out.at("samples") == 5);
  const nlohmann::json& b = out.at("nodes").at(1);
  CHECK(b.at("name") == "B");
  const double expected = std::acos(-0.8) * 180.0 / std::acos(-1.0) - 90.0;
  CHECK(std::abs(b.at("max_skew_deg").get<double>() - expected) < 1e-6);  // double chain; 1e-6°: acos of a rounded cosine
  CHECK(b.at("max_skew_time_s") == 2.0);
  CHECK(b.at("trs").at("max_skew_deg").get<double>() < 0.005);
  CHECK(out.at("shearing") == nlohmann::json::array({"B", "C"}));
  const auto text = inspect(path + " --sample 5");
  CHECK(text.out.find("at t = 2.000 s: B shears by 53.13 deg") != std::string::npos);
  // The lint reads every sampled time.
  CHECK(inspect(path + " --sample 5 --max-skew 50").exitCode == 3);
  CHECK(inspect(path + " --at 1 --max-skew 50").exitCode == 0);
  // --animation picks by name.
  const auto turned = inspect(path + " --at 1 --animation turn --json");
  REQUIRE_MESSAGE(turned.exitCode == 0, turned.err);
  CHECK(nlohmann::json::parse(turned.out).at("animation") == "turn");

  // Usage and input errors, one line each.
  CHECK(inspect(path + " --at 1 --sample 3").exitCode == 2);
  CHECK(inspect(path + " --animation turn").exitCode == 2);
  CHECK(inspect(path + " --sample 1").exitCode == 2);
  CHECK(inspect(path + " --at nan").exitCode == 2);
  const auto unknown = inspect(path + " --at 1 --animation walk");
  CHECK(unknown.exitCode == 1);
  CHECK(unknown.err.find("no animation named \"walk\" (the file has \"grow\", \"turn\")") != std::string::npos);
  const auto none = inspect(write("still.gltf", kAbc).string() + " --at 0");
  CHECK(none.exitCode == 1);
  CHECK(none.err.find("has no animation") != std::string::npos);
}

TEST_CASE("animations: broken channels and accessors are one line naming what is wrong") {
  struct Case {
    std::string name, expected;
    std::function<std::string(AnimatedFile&)> build;
  };
  const auto one = [](AnimatedFile& f, int input, int output, const char* path, int node, const char* interpolation) {
    return f.text(kRigNodes, {{{"samplers", {sampler(input, output, interpolation)}}, {"channels", {channel(0, node, path)}}}});
  };
  const std::vector<Case> cases{
      {"type", "is SCALAR, not VEC3", [&](AnimatedFile& f) { return one(f, f.add({0, 1}, "SCALAR"), f.add({1, 2}, "SCALAR"), "translation", 0, "LINEAR"); }},
      {"nan", "NaN", [&](AnimatedFile& f) {
         return one(f, f.add({0, 1}, "SCALAR"), f.add({1, 1, 1, std::nanf(""), 1, 1}, "VEC3"), "scale", 0, "LINEAR");
       }},
      {"order", "do not increase", [&](AnimatedFile& f) { return one(f, f.add({1, 0}, "SCALAR"), f.add({1, 1, 1, 2, 1, 1}, "VEC3"), "scale", 0, "LINEAR"); }},
      {"count", "2 values for 3 key times", [&](AnimatedFile& f) {
         return one(f, f.add({0, 1, 2}, "SCALAR"), f.add({1, 1, 1, 2, 1, 1}, "VEC3"), "scale", 0, "LINEAR");
       }},
      {"spline", "a cubic spline needs 3 per key", [&](AnimatedFile& f) {
         return one(f, f.add({0, 1}, "SCALAR"), f.add({1, 1, 1, 2, 1, 1}, "VEC3"), "scale", 0, "CUBICSPLINE");
       }},
      {"node", "targets node 9, but the file has 3 nodes", [&](AnimatedFile& f) {
         return one(f, f.add({0, 1}, "SCALAR"), f.add({1, 1, 1, 2, 1, 1}, "VEC3"), "scale", 9, "LINEAR");
       }},
      {"accessor", "accessor 7 does not exist", [&](AnimatedFile& f) { return one(f, f.add({0, 1}, "SCALAR"), 7, "scale", 0, "LINEAR"); }},
      {"interpolation", "unknown interpolation \"SMOOTH\"", [&](AnimatedFile& f) {
         return one(f, f.add({0, 1}, "SCALAR"), f.add({1, 1, 1, 2, 1, 1}, "VEC3"), "scale", 0, "SMOOTH");
       }},
      {"past", "runs past its buffer view", [&](AnimatedFile& f) {
         const int in = f.add({0, 1}, "SCALAR");
         const int out = f.add({1, 1, 1, 2, 1, 1}, "VEC3");
         f.accessors[static_cast<std::size_t>(out)]["count"] = 3;  // 36 bytes from a 24-byte view
         return one(f, in, out, "scale", 0, "LINEAR");
       }},
      {"matrix", "gives a matrix", [&](AnimatedFile& f) {
         nlohmann::json nodes = kRigNodes;
         nodes[2].erase("translation");
         nodes[2]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
         const int in = f.add({0, 1}, "SCALAR");
         const int out = f.add({1, 1, 1, 2, 1, 1}, "VEC3");
         return f.text(nodes, {{{"samplers", {sampler(in, out, "LINEAR")}}, {"channels", {channel(0, 2, "scale")}}}});
       }},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    AnimatedFile f;
    const auto path = write("anim-" + c.name + ".gltf", c.build(f));
    const io::GltfLoadResult r = io::loadGltfFile(path);
    CHECK_FALSE(r.file);
    CHECK_MESSAGE(r.error.find(c.expected) != std::string::npos, r.error);
    CHECK(r.error.find('\n') == std::string::npos);
    const auto cli = inspect(path.string());
    CHECK(cli.exitCode == 1);
    CHECK(std::count(cli.err.begin(), cli.err.end(), '\n') == 1);
  }
}

TEST_CASE("loadGltfBytes reads the same file from memory, and reads no other file") {
  const std::string rig = rigFile();
  const io::GltfLoadResult fromFile = io::loadGltfFile(write("rig-memory.gltf", rig));
  const io::GltfLoadResult fromBytes = io::loadGltfBytes(rig, "rig-memory.gltf");
  REQUIRE_MESSAGE(fromFile.file, fromFile.error);
  REQUIRE_MESSAGE(fromBytes.file, fromBytes.error);
  REQUIRE(fromBytes.file->nodes.size() == fromFile.file->nodes.size());
  for (std::size_t i = 0; i < fromFile.file->nodes.size(); ++i) CHECK(fromBytes.file->nodes[i].local == fromFile.file->nodes[i].local);
  REQUIRE(fromBytes.file->animations.size() == 2);
  CHECK(fromBytes.file->animations[1].channels[1].values == fromFile.file->animations[1].channels[1].values);
  // A .glb from memory too.
  const io::GltfLoadResult glbBytes = io::loadGltfBytes(glb(kAbc), "abc.glb");
  REQUIRE_MESSAGE(glbBytes.file, glbBytes.error);
  CHECK(glbBytes.file->scene.hierarchy.size() == 3);
  // An external buffer is not looked up from memory, even when the file exists.
  write("exists.bin", std::string(12, '\0'));
  const std::string external = "exists.bin";  // beside the .gltf below
  const io::GltfLoadResult refused = io::loadGltfBytes(
      R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + external + R"(","byteLength":12}],"nodes":[{"name":"X"}]})", "mem.gltf");
  CHECK_FALSE(refused.file);
  CHECK_MESSAGE(refused.error.find("mem.gltf: not a readable glTF file") == 0, refused.error);
  CHECK(refused.error.find('\n') == std::string::npos);
  // The same buffer from a file on disk (its folder holds exists.bin) loads: the refusal is the memory loader's.
  CHECK(io::loadGltfFile(write("external.gltf", R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + external +
                                                    R"(","byteLength":12}],"nodes":[{"name":"X"}]})"))
            .file);
}
