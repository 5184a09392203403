// Scene files: round trip, every kind of malformed file, and saves that cannot lose data.
#include <limits>
#include <doctest/doctest.h>

#include "test_support.hpp"

#include <skewlab/io/atomic_write.hpp>
#include <skewlab/io/scene_file.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace skewlab;

namespace {

std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("skewlab-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void checkSameScene(const Scene& a, const Scene& b) {
  REQUIRE(a.hierarchy.size() == b.hierarchy.size());
  CHECK(a.name == b.name);
  for (NodeIndex i = 0; i < a.hierarchy.size(); ++i) {
    const auto& x = a.hierarchy[i];
    const auto& y = b.hierarchy[i];
    CHECK(x.name == y.name);
    CHECK(x.parent == y.parent);
    CHECK(x.local.position == y.local.position);  // floats are written as their shortest round-trip decimal
    CHECK(x.local.scale == y.local.scale);
    CHECK(x.shape.width == y.shape.width);
    CHECK(x.shape.height == y.shape.height);
    CHECK(x.rotationForm == y.rotationForm);
    // Euler-form rotations come back within 4 float eps per quaternion component (savedEulerDegrees);
    // matrix entries are quadratic in q (|d r_ij| <= 4 |q| |dq| = 16 eps), and mat3_cast rounds each
    // side by ~3 eps: 32 eps.
    CHECK(test::maxAbsDiff(glm::mat3_cast(x.local.rotation), glm::mat3_cast(y.local.rotation)) <=
          32 * test::eps<float>());
  }
}

std::string errorOf(const std::string& text) {
  const SceneLoadResult r = parseScene(text, "scene.json");
  CHECK_FALSE(r);
  CHECK_FALSE(r.scene.has_value());
  return r.error;
}

const char* kValid = R"({
  "format": "skewlab-scene", "version": 1, "name": "t",
  "nodes": [
    {"name": "B", "parent": "A", "position": [2, 2, 0], "rotation": {"euler_deg": [0, 0, 38]}},
    {"name": "A", "scale": [2, 1, 1], "shape": {"width": 1, "height": 0.5}},
    {"name": "Q", "parent": null, "rotation": {"quaternion": {"w": 2, "x": 0, "y": 0, "z": 0}}}
  ]
})";

}  // namespace

TEST_CASE("every preset survives save and load") {
  const auto dir = freshDir("roundtrip");
  for (auto name : presetNames()) {
    CAPTURE(name);
    const Scene s = *makePreset(name);
    const auto path = dir / (std::string(name) + ".json");
    REQUIRE(saveSceneFile(s, path));
    const SceneLoadResult back = loadSceneFile(path);
    REQUIRE_MESSAGE(back, back.error);
    checkSameScene(s, *back.scene);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("random scenes round-trip through text, quaternion and Euler forms alike") {
  test::Random rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    Scene s{"random", rng.hierarchy<float>(12, false)};
    for (NodeIndex i = 0; i < s.hierarchy.size(); ++i) {
      s.hierarchy[i].rotationForm = rng.chance(0.5) ? RotationForm::euler : RotationForm::quaternion;
      s.hierarchy[i].shape = {float(rng.uniform(0.1, 3)), float(rng.uniform(0.1, 3))};
    }
    const SceneLoadResult back = parseScene(serializeScene(s), "mem");
    REQUIRE_MESSAGE(back, back.error);
    checkSameScene(s, *back.scene);
  }
}

TEST_CASE("loading sorts parents before children and normalises quaternions") {
  const SceneLoadResult r = parseScene(kValid, "scene.json");
  REQUIRE_MESSAGE(r, r.error);
  const Hierarchy& h = r.scene->hierarchy;
  CHECK(h[0].name == "A");
  CHECK(h[1].name == "B");
  CHECK(h[1].parent == 0);
  CHECK(h[1].rotationForm == RotationForm::euler);
  CHECK(h[2].rotationForm == RotationForm::quaternion);
  CHECK(h[2].local.rotation.w == doctest::Approx(1.0f));
  CHECK(h[0].shape.height == 0.5f);
}

// Found by skewlab_fuzz_scene_json: a component near 1e37 made the float length overflow to inf, so
// the stored quaternion became q / inf = 0 and the saved file could not be loaded again.
TEST_CASE("a quaternion with a huge component normalises, saves and loads again") {
  const std::string text = R"({"format": "skewlab-scene", "version": 1, "name": "q", "nodes": [
    {"name": "K", "parent": null, "rotation": {"quaternion": {"w": 2.2e37, "x": 0.5, "y": 0.1, "z": 0.5}}}]})";
  const SceneLoadResult r = parseScene(text, "huge.json");
  REQUIRE_MESSAGE(r, r.error);
  const Quat<float> q = r.scene->hierarchy[0].local.rotation;
  // The other components are ~0.5 / 2.2e37 = 2.3e-38: the result is (1, 0, 0, 0) to float rounding.
  CHECK(q.w == 1.0f);
  CHECK(std::abs(q.x) < 1e-37f);
  CHECK(std::abs(q.z) < 1e-37f);
  const SceneLoadResult back = parseScene(serializeScene(*r.scene), "mem");
  REQUIRE_MESSAGE(back, back.error);
  CHECK(back.scene->hierarchy[0].local.rotation.w == 1.0f);
}

// Found by skewlab_fuzz_scene_json: near gimbal lock the saved pitch came from asin(sin y), which
// amplifies float rounding by 1 / cos y: 91 degrees was saved as 89.0003 and reloaded 1.9e-6 off.
// Then (CI, 2026-12-15) [1, 91, 36]: with the pitch right, x and z (ill-conditioned there: only
// x + z is well determined) were extracted in float and rounded to 1e-4 degree, 1.3e-6 off.
namespace {
// max_i |a_i - sign b_i| over the quaternion's components, the sign taken from a.b (q and -q are
// the same rotation).
float quaternionDistance(const Quat<float>& a, const Quat<float>& b) {
  const float sign = glm::dot(a, b) < 0.0f ? -1.0f : 1.0f;
  const std::array<float, 4> ca = quatComponents(a), cb = quatComponents(b);  // never a[k]: see quatComponents
  float d = 0;
  for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(ca[k] - sign * cb[k]));
  return d;
}
Scene oneEulerNode(const Vec3<float>& degreesXYZ) {
  const std::string text = R"({"format": "skewlab-scene", "version": 1, "name": "c", "nodes": [
    {"name": "A", "parent": null, "rotation": {"euler_deg": [)" +
                           std::to_string(degreesXYZ.x) + ", " + std::to_string(degreesXYZ.y) + ", " +
                           std::to_string(degreesXYZ.z) + "]}}]}";
  const SceneLoadResult r = parseScene(text, "gimbal.json");
  REQUIRE_MESSAGE(r, r.error);
  return *r.scene;
}
}  // namespace

TEST_CASE("Euler angles near gimbal lock survive save and load") {
  // 4 eps is the saver's contract (scene_file.cpp, savedEulerDegrees): the shortest text whose reload
  // is within 4 float eps of the stored quaternion, else the float nearest each exact angle (~2 eps).
  const float tolerance = 4 * std::numeric_limits<float>::epsilon();
  std::vector<Vec3<float>> angles{{0, 91, 18}, {1, 91, 36}, {0, 90, 0}, {-179, -90, 179}, {45, 89.999f, -30}};
  test::Random rng(2026);
  for (int i = 0; i < 2000; ++i)  // pitch within 1 degree of +-90, the other two anywhere
    angles.emplace_back(float(rng.uniform(-180, 180)), float((rng.chance(0.5) ? 90 : -90) + rng.uniform(-1, 1)),
                        float(rng.uniform(-180, 180)));
  for (int i = 0; i < 2000; ++i)
    angles.emplace_back(float(rng.uniform(-180, 180)), float(rng.uniform(-90, 90)), float(rng.uniform(-180, 180)));
  float worst = 0;
  for (const Vec3<float>& e : angles) {
    CAPTURE(e.x);
    CAPTURE(e.y);
    CAPTURE(e.z);
    const Scene scene = oneEulerNode(e);
    const SceneLoadResult back = parseScene(serializeScene(scene), "mem");
    REQUIRE_MESSAGE(back, back.error);
    const float d = quaternionDistance(scene.hierarchy[0].local.rotation, back.scene->hierarchy[0].local.rotation);
    worst = std::max(worst, d);
    CHECK(d <= tolerance);
  }
  MESSAGE("worst quaternion change over a save and load: " << worst / std::numeric_limits<float>::epsilon() << " eps");
}

TEST_CASE("saved Euler angles are the short decimals a person typed, and never -0") {
  const Scene scene = oneEulerNode({0, 0, 38});
  const std::string saved = serializeScene(scene);
  CAPTURE(saved);
  // The quaternion of 38 degrees is 37.9999996 degrees exactly; the shortest faithful text is 38.
  CHECK(saved.find("\"euler_deg\": [\n          0.0,\n          0.0,\n          38.0\n") != std::string::npos);
  CHECK(saved.find("-0.0") == std::string::npos);
  const Scene mixed = oneEulerNode({12.5f, -33.25f, 170});
  const std::string savedMixed = serializeScene(mixed);
  CAPTURE(savedMixed);
  CHECK(savedMixed.find("12.5,") != std::string::npos);
  CHECK(savedMixed.find("-33.25,") != std::string::npos);
  CHECK(savedMixed.find("170.0\n") != std::string::npos);
}

TEST_CASE("each kind of malformed scene gives one clear error with its position") {
  struct Case {
    std::string what;
    std::string text;
    std::string expected;  // a substring of the message, including line:column where it applies
  };
  const std::string head = R"({"format": "skewlab-scene", "version": 1, "nodes": [)";
  const std::vector<Case> cases{
      {"bad JSON", "{\n  \"format\": \"skewlab-scene\",\n  \"nodes\": [ }", "scene.json:3:"},
      {"bad JSON names a syntax error", "{\"a\": tru}", "invalid JSON: syntax error"},
      {"empty file", "", "scene.json:1:1: invalid JSON"},
      {"not an object", "[1, 2]", "top level must be a JSON object"},
      {"wrong format", R"({"format": "other", "version": 1, "nodes": []})", "scene.json:1:12: \"format\" must be"},
      {"wrong version", R"({"format": "skewlab-scene", "version": 7, "nodes": [{"name": "A"}]})", "unsupported version 7"},
      {"no nodes", R"({"format": "skewlab-scene", "version": 1, "nodes": []})", "non-empty array"},
      {"unknown key", head + "\n{\"name\": \"A\", \"positon\": [0, 0, 0]}]}", "scene.json:2:15: unknown key \"positon\""},
      {"unknown parent", head + "\n{\"name\": \"A\"},\n{\"name\": \"B\", \"parent\": \"Z\"}]}",
       "scene.json:3:25: node \"B\" has unknown parent \"Z\""},
      {"cycle", head + R"({"name": "A", "parent": "B"}, {"name": "B", "parent": "A"}]})", "parent cycle"},
      {"self parent", head + R"({"name": "A", "parent": "A"}]})", "parent cycle through node \"A\""},
      {"duplicate name", head + R"({"name": "A"}, {"name": "A"}]})", "duplicate node name \"A\""},
      {"missing name", head + R"({"parent": null}]})", "needs a non-empty string \"name\""},
      {"non-finite number", head + R"({"name": "A", "scale": [1e999, 1, 1]}]})", "scene.json:1:77: invalid JSON: number overflow parsing '1e999'"},
      {"float overflow", head + R"({"name": "A", "position": [1e39, 1, 1]}]})", "is not a finite float"},
      {"string for a number", head + R"({"name": "A", "position": [0, "1", 0]}]})", "nodes[0].position[1] must be a number"},
      {"wrong length", head + R"({"name": "A", "scale": [1, 1]}]})", "must be an array of 3 numbers"},
      {"zero-size shape", head + R"({"name": "A", "shape": {"width": 0, "height": 1}}]})", "shape width must be > 0"},
      {"negative shape", head + R"({"name": "A", "shape": {"width": 1, "height": -2}}]})", "shape height must be > 0"},
      {"zero quaternion", head + R"({"name": "A", "rotation": {"quaternion": {"w": 0, "x": 0, "y": 0, "z": 0}}}]})",
       "zero length"},
      {"control character in a key", head + "{\"name\": \"A\", \"par\\nt\": null}]}", "unknown key \"par\\nt\""},
      {"two rotation forms", head + R"({"name": "A", "rotation": {"euler_deg": [0,0,0], "quaternion": {}}}]})",
       "must be {\"euler_deg\""},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const std::string error = errorOf(c.text);
    CHECK_MESSAGE(error.find(c.expected) != std::string::npos, error);
    CHECK(error.find('\n') == std::string::npos);  // one line
    CHECK(error.rfind("scene.json", 0) == 0);      // names the file
  }
}

TEST_CASE("loading a missing file names it") {
  const SceneLoadResult r = loadSceneFile("/nonexistent/dir/x.json");
  CHECK_FALSE(r);
  CHECK(r.error.find("/nonexistent/dir/x.json") != std::string::npos);
}

TEST_CASE("a failed save leaves the previous file intact and loadable") {
  const auto dir = freshDir("failsave");
  const auto path = dir / "scene.json";
  const Scene abc = *makePreset("abc");
  REQUIRE(saveSceneFile(abc, path));
  const std::string before = readAll(path);

  SUBCASE("directory not writable: the temp file cannot be created") {
    if (::geteuid() == 0) {
      // root ignores directory permissions; use a path whose parent is a regular file instead.
      const SceneSaveResult r = saveSceneFile(*makePreset("deep"), path / "child.json");
      CHECK_FALSE(r);
    } else {
      ::chmod(dir.c_str(), 0500);
      const SceneSaveResult r = saveSceneFile(*makePreset("deep"), path);
      ::chmod(dir.c_str(), 0700);
      CHECK_FALSE(r);
      CHECK(r.error.find(path.string()) != std::string::npos);
    }
  }
#if !defined(__EMSCRIPTEN__)  // WebAssembly has no processes to lower a file size limit in
  SUBCASE("the write fails part-way (file size limit, as on a full disk)") {
    // A child process lowers RLIMIT_FSIZE below the scene's size, so write() fails with EFBIG
    // after the first bytes: the same path as ENOSPC on a full disk.
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{64, 64};
      ::setrlimit(RLIMIT_FSIZE, &limit);
      const SceneSaveResult r = saveSceneFile(*makePreset("deep"), path);
      ::_exit(r ? 0 : (r.error.find("write failed") != std::string::npos ? 42 : 1));
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 42);
  }
#endif
  SUBCASE("the target is a directory: rename fails after the temp file was written") {
    const auto target = dir / "a-directory";
    std::filesystem::create_directories(target / "inside");
    const SceneSaveResult r = saveSceneFile(abc, target);
    CHECK_FALSE(r);
    CHECK(std::filesystem::is_directory(target));
  }
  CHECK(readAll(path) == before);
  const SceneLoadResult again = loadSceneFile(path);
  CHECK(again);
  // No temp files are left behind.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.path().filename().string().find(".tmp-") != std::string::npos;
  CHECK(entries == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a scene's policy and per-node inherit load, save and load again") {
  const std::string text = R"({"format": "skewlab-scene", "version": 1, "name": "rig", "policy": "blender-full",
    "nodes": [{"name": "A", "scale": [2, 1, 1]},
              {"name": "B", "parent": "A", "position": [2, 2, 0], "inherit": "blender-none"},
              {"name": "C", "parent": "B", "inherit": "blender-aligned"}]})";
  const SceneLoadResult first = parseScene(text, "rig.json");
  REQUIRE_MESSAGE(first, first.error);
  CHECK(first.scene->policy == "blender-full");
  const Hierarchy& h = first.scene->hierarchy;
  CHECK(h[*h.find("A")].inherit.empty());
  CHECK(h[*h.find("B")].inherit == "blender-none");
  CHECK(h[*h.find("C")].inherit == "blender-aligned");
  const SceneLoadResult again = parseScene(serializeScene(*first.scene), "again.json");
  REQUIRE_MESSAGE(again, again.error);
  CHECK(again.scene->policy == "blender-full");
  for (NodeIndex i = 0; i < h.size(); ++i) CHECK(again.scene->hierarchy[i].inherit == h[i].inherit);
  // A scene without them writes neither key (older files stay as they were).
  const std::string plain = serializeScene(*makePreset("abc"));
  CHECK(plain.find("\"policy\"") == std::string::npos);
  CHECK(plain.find("\"inherit\"") == std::string::npos);
}

TEST_CASE("a node's inherit travels with the node through reparent and removeSubtree") {
  Hierarchy h;
  const NodeIndex a = h.add("A", "", Transform{});
  const NodeIndex b = h.add("B", "A", Transform{});
  const NodeIndex c = h.add("C", "", Transform{});
  h[b].inherit = "fbx-rrs";
  h[c].inherit = "fbx-rrss";
  h.reparent(a, c);  // C moves before A: indices change
  CHECK(h[*h.find("B")].inherit == "fbx-rrs");
  CHECK(h[*h.find("C")].inherit == "fbx-rrss");
  CHECK(h.cast<double>()[*h.find("B")].inherit == "fbx-rrs");
  h.removeSubtree(*h.find("A"));
  REQUIRE(h.size() == 1);
  CHECK(h[0].inherit == "fbx-rrss");
}

TEST_CASE("a node's inherit must be a policy the scene's policy accepts, the error names both") {
  const std::string head = R"({"format": "skewlab-scene", "version": 1, )";
  struct Case {
    std::string what, text, expected;
  };
  const std::vector<Case> cases{
      {"unknown scene policy", head + R"("policy": "maya", "nodes": [{"name": "A"}]})",
       "scene.json:1:53: \"policy\" must be a policy name (see skewlab policies), got \"maya\""},
      {"unknown inherit", head + R"("policy": "fbx-rsrs", "nodes": [{"name": "A", "inherit": "fbx"}]})",
       "node \"A\": \"inherit\" must be a policy name, got \"fbx\""},
      {"inherit without policy", head + R"("nodes": [{"name": "A", "inherit": "fbx-rrs"}]})",
       "node \"A\": \"inherit\" needs the scene's \"policy\""},
      {"another family", head + "\"policy\": \"blender-full\",\n\"nodes\": [{\"name\": \"A\", \"inherit\": \"fbx-rrs\"}]}",
       "scene.json:2:36: node \"A\": inherit \"fbx-rrs\" (FBX) is not of the family of the scene's policy \"blender-full\" "
       "(Blender)"},
      {"a family without per-node modes", head + R"("policy": "chain", "nodes": [{"name": "A", "inherit": "trs"}]})",
       "the scene's policy \"chain\" has no per-node modes"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const std::string error = errorOf(c.text);
    CHECK_MESSAGE(error.find(c.expected) != std::string::npos, error);
    CHECK(error.find('\n') == std::string::npos);
  }
  // Its own name and another mode of its family load.
  CHECK(parseScene(head + R"("policy": "chain", "nodes": [{"name": "A", "inherit": "chain"}]})", "s.json"));
  CHECK(parseScene(head + R"("policy": "fbx-rrs", "nodes": [{"name": "A", "inherit": "fbx-rsrs"}]})", "s.json"));
}
