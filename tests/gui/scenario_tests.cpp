// GUI scenarios (label gui): `skewlab app` (skewlab_gui_dev) driven by an input script
// from tests/gui/data, in the headless OSMesa path or in the real GLFW window under Xvfb. Each case
// parses the dumped state (--dump-state) and checks it, and where the dump holds numbers, checks
// them against core's own evaluation done here: the scene as dumped (core's parser), the policy by
// name (core's catalogue), the decompositions by core's functions. The lesson ids come from the
// lesson registry, not from --help. Each TEST_CASE is its own CTest test (doctest_discover_tests).
//   render.app_abc_golden / render.app_abc_zh_golden: the whole UI against screenshots/app-abc*.png;
//   SKEWLAB_BLESS set: bless it (cmake --build <dir> --target bless-goldens blesses every golden).
#include <doctest/doctest.h>

#include "gui/lessons/lesson.hpp"
#include "lessons/story.hpp"
#include "lessons/factor_chain.hpp"
#include "lessons/polar.hpp"
#include "lessons/snuggle.hpp"
#include "headless/png_writer.hpp"
#include "text/number_format.hpp"

// tests/support (the GUI tests' CMakeLists adds no include path for it).
#include "../support/golden_image.hpp"
#include "../support/run_process.hpp"

#include <skewlab/decompose/affine.hpp>
#include <skewlab/decompose/polar.hpp>
#include <skewlab/io/scene_file.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace skewlab;

namespace {

constexpr float kEps = std::numeric_limits<float>::epsilon();

/// Where a case writes its files: build/.../tests/gui/work/CASE*.
fs::path work(const std::string& name) {
  fs::create_directories(SKEWLAB_GUI_WORK);
  return fs::path(SKEWLAB_GUI_WORK) / name;
}

/// A script or scene file in tests/gui/data.
std::string data(const std::string& file) { return (fs::path(SKEWLAB_GUI_DATA) / file).string(); }

std::string quoted(std::initializer_list<std::string> args) {
  std::string line;
  for (const std::string& a : args) line += " " + test::shellQuote(a);
  return line;
}

/// `skewlab app ARGS` (ARGS already quoted), with `env` (VAR=VALUE ..., a wrapper) in front.
test::ProcessResult runApp(int expectedExit, const std::string& args, const std::string& prefix = "") {
  const std::string line = prefix + (prefix.empty() ? "" : " ") + test::shellQuote(SKEWLAB_APP_EXE) + args;
  test::ProcessResult r = test::runCommand(line);
  INFO(line << "\n  stdout: " << r.out << "\n  stderr: " << r.err);
  REQUIRE(r.exitCode == expectedExit);
  return r;
}
test::ProcessResult runApp(int expectedExit, std::initializer_list<std::string> args) { return runApp(expectedExit, quoted(args)); }

json readJson(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path.string());
  return json::parse(in);
}

/// Runs the app with ARGS plus --dump-state PATH and returns the dump.
json dumpAfter(const fs::path& path, const std::string& args, const std::string& prefix = "") {
  fs::remove(path);
  runApp(0, args + quoted({"--dump-state", path.string()}), prefix);
  return readJson(path);
}

/// The dumped scene's node `name`.
const json& node(const json& state, const std::string& name) {
  for (const json& n : state.at("scene").at("nodes"))
    if (n.at("name") == name) return n;
  FAIL("no node " << name << " in the dumped scene");
  throw 0;  // not reached: FAIL throws
}

/// The dumped scene, parsed by core's scene parser (the way a saved file is read back).
Scene dumpedScene(const json& state) {
  SceneLoadResult loaded = parseScene(state.at("scene").dump(), "the dumped scene");
  REQUIRE_MESSAGE(loaded, loaded.error);
  return std::move(*loaded.scene);
}

/// The dumped world matrix of node `name` (column-major, as the dump writes it).
Mat4<float> dumpedWorld(const json& state, const std::string& name) {
  const json& columns = state.at("world").at(name);
  Mat4<float> m(0.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = columns.at(static_cast<std::size_t>(c)).at(static_cast<std::size_t>(r)).get<float>();
  return m;
}

float maxAbsDiff(const Mat4<float>& a, const Mat4<float>& b) {
  float d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

// The tolerance between a dumped world matrix and core's evaluation of the dumped scene. The dump
// writes the world matrices exactly (float -> double -> shortest text) but a rotation in its
// authored form, Euler degrees, whose reload is within 4 float eps of the app's quaternion per
// component (core/io/scene_file.cpp, savedEulerDegrees). A rotation matrix entry is quadratic in
// q, sum_k |dR_ij/dq_k| <= 4 sqrt(2) for a unit q, so an entry moves by <= 4 sqrt(2) * 4 eps ~ 23 eps;
// the parents' scales in these scenes are <= 2 (46 eps), and each side rounds its own products
// (<= 8 eps each for entries <= 2): 62 eps, so 64 eps. (Where the Euler text is exact, e.g. 68.0,
// the two agree bit for bit.)
constexpr float kWorldTolerance = 64 * kEps;

/// Every node's dumped world matrix against core's `policy` evaluating the dumped scene.
void checkWorldIsCores(const json& state, const std::string& policy) {
  const Scene scene = dumpedScene(state);
  const WorldMatrices<float> core = evaluateWorld(scene.hierarchy, policy);
  REQUIRE(state.at("world").size() == static_cast<std::size_t>(scene.hierarchy.size()));
  for (NodeIndex i = 0; i < scene.hierarchy.size(); ++i) {
    const std::string& name = scene.hierarchy[i].name;
    CAPTURE(name);
    CHECK(maxAbsDiff(dumpedWorld(state, name), core.world[static_cast<std::size_t>(i)]) <= kWorldTolerance);
  }
}

/// A usage error (exit 2) or an input error (exit 1) is one line on stderr, as the dispatcher writes it.
void checkOneLineError(const test::ProcessResult& r) {
  INFO("stderr: " << r.err);
  REQUIRE(!r.err.empty());
  CHECK(r.err.back() == '\n');
  CHECK(r.err.find('\n') == r.err.size() - 1);
  if (r.exitCode == 2) {
    CHECK(r.err.rfind("skewlab app: ", 0) == 0);
    CHECK(r.err.find("(see 'skewlab app --help')") != std::string::npos);
  } else {
    CHECK(r.err.rfind("skewlab: ", 0) == 0);
  }
}

/// B's rotation z as dumped (degrees) and the check that it is the only rotation.
float rotationZ(const json& state, const std::string& name) {
  const json& e = node(state, name).at("rotation").at("euler_deg");
  CHECK(e.at(0).get<float>() == 0.0f);
  CHECK(e.at(1).get<float>() == 0.0f);
  return e.at(2).get<float>();
}

// The inspector's drag speed is 0.5 degrees per pixel: a drag of N px moves rotation z by N / 2
// degrees. One pixel either way (0.5 degree) is the slack for where ImGui starts the drag.
constexpr float kDegreesPerPixel = 0.5f;
constexpr float kAbcRotationB = 38.0f;  // core's abc preset (scene.hpp)

/// The drag of drag_rotation_z.script / window_drag_then_text_size.script: 60 px to the right.
void checkDragOf60Pixels(const json& state) {
  const float z = rotationZ(state, "B");
  MESSAGE("B rotation z after the drag: " << z << " deg");
  CHECK(std::abs(z - (kAbcRotationB + 60 * kDegreesPerPixel)) <= kDegreesPerPixel);
}

bool haveXvfb() { return test::runCommand("command -v xvfb-run").exitCode == 0; }

/// CTest reports the case as skipped (SKIP_REGULAR_EXPRESSION "SKIPPED:") when xvfb-run is missing.
bool skipWithoutXvfb(const char* what) {
  if (haveXvfb()) return false;
  std::printf("SKIPPED: xvfb-run not found; %s needs Xvfb (apt-get install xvfb)\n", what);
  return true;
}

/// The real window under Xvfb: XDG_CONFIG_HOME (imgui.ini) set to `config` when given. LeakSanitizer
/// cannot attribute the allocations of Mesa's llvmpipe JIT under Xvfb's GLX, so the window run
/// keeps ASan/UBSan but not LSan; the headless runs keep it.
std::string xvfbPrefix(const fs::path& config = {}, const std::string& extraEnv = "") {
  std::string env = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1";
  if (!config.empty()) env += " XDG_CONFIG_HOME=" + test::shellQuote(config.string());
  if (!extraEnv.empty()) env += " " + extraEnv;
  return "env " + env + " timeout 120 xvfb-run -a -s '-screen 0 1280x800x24'";
}

/// The line `key=` of imgui.ini, "" if none.
std::string iniLine(const fs::path& ini, const std::string& key) {
  std::ifstream in(ini);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + "=", 0) == 0) return line;
  return "";
}

headless::PngReadResult readPngChecked(const fs::path& path) {
  headless::PngReadResult png = headless::readPng(path);
  REQUIRE_MESSAGE(png.error.empty(), png.error);
  return png;
}

/// `actual` matches `golden` within the README's tolerance (tests/support/golden_image.hpp); on a
/// mismatch the diff is written beside `actual`.
void checkSamePicture(const fs::path& actual, const fs::path& golden, const std::string& what) {
  const headless::PngReadResult a = readPngChecked(actual), g = readPngChecked(golden);
  const test::GoldenComparison c = test::compareToGolden(a.image, g.image);
  if (c.passes()) return;
  fs::path diff = actual;
  diff.replace_extension(".diff.png");
  if (c.sameSize) (void)headless::writePng(diff, c.diff);
  FAIL(what << ": " << actual.string() << " differs from " << golden.string() << ": " << c.summary(a.image, g.image)
            << (c.sameSize ? "; diff: " + diff.string() : std::string()));
}

/// The whole UI after 3 frames at 1280x720 against screenshots/NAME (SKEWLAB_BLESS set: bless it).
void checkAppGolden(const std::string& name, const std::string& caseName, std::initializer_list<std::string> args) {
  const fs::path actual = work(caseName + ".actual.png");
  fs::remove(actual);
  runApp(0, quoted(args) + quoted({"--size", "1280x720", "--frames", "3", "--screenshot", actual.string()}));
  const fs::path golden = fs::path(SKEWLAB_SCREENSHOTS_DIR) / name;
  if (std::getenv("SKEWLAB_BLESS") != nullptr) {
    fs::copy_file(actual, golden, fs::copy_options::overwrite_existing);
    MESSAGE("blessed " << golden.string());
    return;
  }
  INFO("re-bless: cmake --build <build dir> --target bless-goldens (or SKEWLAB_BLESS=1 ctest -R " << caseName << ")");
  checkSamePicture(actual, golden, "full-UI golden mismatch");
}

}  // namespace

TEST_CASE("gui.drag_rotation_slider_changes_world") {
  const json state = dumpAfter(work("drag.json"), quoted({"--frames", "8", "--script", data("drag_rotation_z.script"),
                                                          "--screenshot", work("drag.png").string()}));
  REQUIRE(state.at("policy") == "chain");
  checkDragOf60Pixels(state);
  // Core's chain evaluation of the abc preset with B's dumped rotation (read by core's parser):
  // every other parameter of the dumped scene is the preset's.
  Scene abc = *makePreset("abc");
  const Scene dumped = dumpedScene(state);
  REQUIRE(dumped.hierarchy.size() == abc.hierarchy.size());
  const NodeIndex b = *abc.hierarchy.find("B");
  for (NodeIndex i = 0; i < abc.hierarchy.size(); ++i) {
    CAPTURE(abc.hierarchy[i].name);
    CHECK(dumped.hierarchy[i].name == abc.hierarchy[i].name);
    CHECK(dumped.hierarchy[i].parent == abc.hierarchy[i].parent);
    CHECK(dumped.hierarchy[i].local.position == abc.hierarchy[i].local.position);
    CHECK(dumped.hierarchy[i].local.scale == abc.hierarchy[i].local.scale);
    if (i != b) CHECK(dumped.hierarchy[i].local.rotation == abc.hierarchy[i].local.rotation);
  }
  abc.hierarchy[b].local.rotation = dumped.hierarchy[b].local.rotation;
  const Mat4<float> coreB = evaluateWorld(abc.hierarchy, "chain").world[static_cast<std::size_t>(b)];
  const Mat4<float> shownB = dumpedWorld(state, "B");
  MESSAGE("world B x axis (" << shownB[0][0] << ", " << shownB[0][1] << "), core's (" << coreB[0][0] << ", " << coreB[0][1] << ")");
  CHECK(maxAbsDiff(shownB, coreB) <= kWorldTolerance);
  // And the chain rule by hand, in double: W_B = diag(2,1,1) * T(2,2,0) * Rz(z): x axis
  // (2 cos z, sin z), y axis (-2 sin z, cos z), origin (4, 2). Same bound: the float evaluation of
  // a rotation within 4 eps of the dumped angle's.
  const double z = rotationZ(state, "B") * M_PI / 180.0;
  const double expected[4][3] = {{2 * std::cos(z), std::sin(z), 0}, {-2 * std::sin(z), std::cos(z), 0}, {0, 0, 1}, {4, 2, 0}};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) CHECK(std::abs(double(shownB[c][r]) - expected[c][r]) <= double(kWorldTolerance));
}

TEST_CASE("gui.policy_keys_switch_policy") {
  const json state = dumpAfter(work("policy_keys.json"), quoted({"--frames", "7", "--script", data("policy_keys.script")}));
  // Keys 2, 4, 3: the last one wins, catalogue row 3.
  REQUIRE(policyCatalog().size() >= 4);
  CHECK(state.at("policy") == "decompose");
  CHECK(state.at("policy") == std::string(policyCatalog()[2].name));
  // The view shows that policy's world: core's decompose evaluation of the (unedited) abc scene.
  CHECK(state.at("dirty") == false);
  CHECK(dumpedScene(state).hierarchy.size() == makePreset("abc")->hierarchy.size());
  checkWorldIsCores(state, "decompose");
  // ... which is not the start-up policy's: the keys really changed what is drawn.
  const Scene scene = dumpedScene(state);
  const NodeIndex b = *scene.hierarchy.find("B");
  CHECK(maxAbsDiff(dumpedWorld(state, "B"), evaluateWorld(scene.hierarchy, "chain").world[static_cast<std::size_t>(b)]) > 1e-3f);
}

TEST_CASE("gui.hierarchy_reparent_by_drag_and_drop") {
  const json state = dumpAfter(work("reparent.json"), quoted({"--frames", "16", "--script", data("reparent_drag.script"),
                                                              "--screenshot", work("reparent.png").string()}));
  CHECK_MESSAGE(node(state, "C").at("parent") == "B", "C should have been dropped onto B");
  CHECK_MESSAGE(node(state, "A").at("parent").is_null(), "dropping A onto its own descendant C must be rejected");
  const json& nodes = state.at("scene").at("nodes");
  REQUIRE(nodes.size() == 3);
  CHECK_MESSAGE(nodes.at(2).at("name") == "C", "nodes must stay parents-first (A, B, C)");
  CHECK(nodes.at(0).at("name") == "A");
  CHECK(nodes.at(1).at("name") == "B");
  // The world drawn is core's chain evaluation of the new tree: C now follows B.
  checkWorldIsCores(state, "chain");
  const Scene scene = dumpedScene(state);
  CHECK(scene.hierarchy[2].parent == *scene.hierarchy.find("B"));
}

namespace {

// Quitting goes through one request (menu, Ctrl+Q, the window's close button; a script's `quit` is
// the close button). With unsaved changes it must ask and keep running until answered.
void checkQuit(const std::string& script, const std::string& wantPopup, bool wantQuit, bool wantDirty) {
  const int frames = 14;
  const json state = dumpAfter(work(script + ".json"), quoted({"--frames", std::to_string(frames), "--script", data(script + ".script"),
                                                               "--screenshot", work(script + ".png").string()}));
  const int drawn = state.at("frames").get<int>();
  MESSAGE(script << ": popup '" << state.at("popup") << "', quitRequested " << state.at("quitRequested") << ", dirty "
                 << state.at("dirty") << ", " << drawn << " frames drawn");
  CHECK(state.at("popup") == wantPopup);
  CHECK(state.at("quitRequested") == wantQuit);
  CHECK(state.at("dirty") == wantDirty);
  const int all = frames + 1;  // + the warm-up frame
  if (wantQuit) CHECK_MESSAGE(drawn < all, "the app should have stopped early");
  else CHECK_MESSAGE(drawn == all, "the app must keep running");
}

}  // namespace

TEST_CASE("gui.quit_with_unsaved_changes_asks") { checkQuit("quit_with_unsaved_changes", "unsaved-changes", false, true); }
// The last frame drawn still showed the question.
TEST_CASE("gui.quit_discard_changes_exits") { checkQuit("quit_discard_changes", "unsaved-changes", true, false); }
TEST_CASE("gui.quit_ctrl_q_cancel_keeps_running") { checkQuit("quit_ctrl_q_cancel", "", false, true); }
TEST_CASE("gui.quit_clean_scene_exits") { checkQuit("quit_clean_scene", "", true, false); }

TEST_CASE("gui.discard_then_cancel_open_keeps_unsaved") {
  // An edit, Ctrl+O, "Discard changes", then Escape in the Open popup: nothing was opened, so the
  // edit is still in the scene and must still count as unsaved.
  const json state = dumpAfter(work("discard_cancel.json"), quoted({"--frames", "14", "--script", data("discard_then_cancel_open.script"),
                                                                    "--screenshot", work("discard_cancel.png").string()}));
  const float z = rotationZ(state, "B");
  MESSAGE("after discard + cancel: dirty " << state.at("dirty") << ", popup '" << state.at("popup") << "', B rotation z " << z);
  CHECK_MESSAGE(state.at("popup") == "", "the Open popup should be closed");
  CHECK_MESSAGE(state.at("dirty") == true, "the edit survived the cancelled open but is no longer marked unsaved");
  // The edit itself (a 40 px drag) is still in the scene, and drawn.
  CHECK(std::abs(z - (kAbcRotationB + 40 * kDegreesPerPixel)) <= kDegreesPerPixel);
  checkWorldIsCores(state, "chain");
}

TEST_CASE("gui.snuggle_reference_resets_on_selection") {
  // The Snuggle tab's "previous frame's U" reference belongs to one node. In `deep`, N7's U is far
  // enough from I that, kept as the reference, it makes N2 choose another candidate. After N7,
  // selecting N2 must snuggle N2 as if N2 had been selected from the start.
  const std::string common = quoted({"--scene", "deep", "--lesson", "snuggle", "--frames", "8"});
  const json fresh = dumpAfter(work("snuggle.fresh.json"), common + quoted({"--select", "N2", "--script", data("snuggle_previous_frame.script")}));
  const json state = dumpAfter(work("snuggle.json"), common + quoted({"--select", "N7", "--script", data("snuggle_previous_frame_then_n2.script"),
                                                                      "--screenshot", work("snuggle.png").string()}));
  const int kFresh = fresh.at("snuggleIndex").get<int>(), kAfter = state.at("snuggleIndex").get<int>();
  MESSAGE("N2's snuggle candidate: #" << kFresh << " selected from the start, #" << kAfter << " after N7");
  CHECK(state.at("selected") == "N2");
  CHECK(fresh.at("selected") == "N2");
  CHECK(kFresh == kAfter);
  // Core's numbers: selected from the start, N2's reference is I (the first frame) and then its
  // own U, which is where the snuggle already is: core's affineDecompose of N2's dumped world.
  const Mat4<float> n2 = dumpedWorld(state, "N2");
  CHECK(maxAbsDiff(n2, dumpedWorld(fresh, "N2")) == 0.0f);
  const AffineDecomposition<float> own = affineDecompose(n2);
  AffineOptions fromOwn;
  fromOwn.snuggleReference = Mat3<double>(own.U);
  CHECK(affineDecompose(n2, fromOwn).snuggleIndex == kFresh);
  // The case can fail: with N7's U kept as the reference, core picks another candidate for N2.
  AffineOptions fromN7;
  fromN7.snuggleReference = Mat3<double>(affineDecompose(dumpedWorld(state, "N7")).U);
  CHECK(affineDecompose(n2, fromN7).snuggleIndex != kFresh);
}

TEST_CASE("gui.view_text_stays_readable") {
  // The view's caption never goes below 20 px and its bottom lines below 15 px at 720 lines (scaled
  // with the height): narrow panels use the compact lines or wrap instead.
  struct Run {
    const char* size;
    double minCaption, minBand;
    std::vector<std::string> args;
  };
  const std::vector<Run> runs = {
      {"960x540", 15, 11.25, {"--split"}},
      {"1280x720", 20, 15, {"--split"}},
      {"1920x1080", 30, 22.5, {"--split"}},
      {"960x540", 15, 11.25, {"--split", "--scene", "deep"}},
      {"1280x720", 20, 15, {"--split", "--policy", "decompose-temporal", "--compare", "decompose"}},
      {"1280x720", 20, 15, {"--lesson", "polar"}},
      {"960x540", 15, 11.25, {"--lesson", "factor-chain"}},
      {"1280x720", 20, 15, {"--text-size", "130"}},
  };
  int k = 0;
  for (const Run& run : runs) {
    std::string args = quoted({"--size", run.size});
    std::string shown = run.size;
    for (const std::string& a : run.args) {
      args += " " + test::shellQuote(a);
      shown += " " + a;
    }
    const std::string png = work("text." + std::to_string(k) + ".png").string();
    const json state = dumpAfter(work("text." + std::to_string(k) + ".json"), args + quoted({"--frames", "2", "--screenshot", png}));
    CAPTURE(shown);
    CAPTURE(png);
    const json& panels = state.at("viewText");
    CHECK_MESSAGE(!panels.empty(), "the dump reports no view text");
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const double caption = panels[p].at("caption").at("px").get<double>(), band = panels[p].at("band").at("px").get<double>();
      const json& lines = panels[p].at("band").at("lines");
      MESSAGE(shown << ", panel " << p << ": caption " << caption << " px, " << lines.size() << " lines at " << band << " px");
      CHECK(!lines.empty());
      CHECK_MESSAGE(caption >= run.minCaption, "the caption shrank below the minimum");
      CHECK_MESSAGE(band >= run.minBand, "the bottom lines shrank below the minimum");
    }
    ++k;
  }
  // A full-width view keeps its lines whole at the preferred 18 px.
  const json state = dumpAfter(work("text.full.json"), quoted({"--size", "1280x720", "--frames", "2"}));
  CHECK(state.at("viewText").at(0).at("band").at("px").get<double>() == 18.0);
  CHECK(state.at("viewText").at(0).at("band").at("compact") == false);
}

TEST_CASE("gui.polar_view_shows_core_step_norms") {
  // The Polar view's bottom line shows core's ||Q_i - Q_(i-1)|| as printed by "%.3e": a norm of
  // 1.8e-07 must not read 0.000e+00 (fixed-point rounding once zeroed everything below 5e-5).
  const json state = dumpAfter(work("polar.json"), quoted({"--lesson", "polar", "--frames", "12", "--script", data("polar_last_iterate.script"),
                                                           "--screenshot", work("polar.png").string()}));
  const int step = state.at("polarStep").get<int>();
  CHECK(step > 0);  // the arrows moved the iterate
  // Core's polar decomposition of the selected node's world (B's), plain and scaled Newton with
  // core's default iteration cap, recording the iterates: the norms the dump reports, bit for bit
  // (the same function on the same float matrix).
  REQUIRE(state.at("selected") == "B");
  const Mat3<float> x = linearPart(dumpedWorld(state, "B"));
  const int cap = PolarOptions{}.maxIterations;
  const PolarResult<float> core[2] = {polarDecompose(x, PolarOptions{PolarMethod::newton, cap, true}),
                                      polarDecompose(x, PolarOptions{PolarMethod::scaled, cap, true})};
  const std::string methods[2] = {"plain", "scaled"};
  bool sawSmallNorm = false;
  for (int panel = 0; panel < 2; ++panel) {
    CAPTURE(methods[panel]);
    const json& norms = state.at("polarStepNorms").at(methods[panel]);
    REQUIRE(norms.size() == core[panel].stepNorms.size());
    for (std::size_t i = 0; i < norms.size(); ++i) CHECK(norms[i].get<float>() == core[panel].stepNorms[i]);
    const std::string line = state.at("viewText").at(static_cast<std::size_t>(panel)).at("band").at("lines").at(0).get<std::string>();
    // Each panel shows iterate min(step, its last); iterate i's line is norm i - 1.
    const int i = std::min(step, static_cast<int>(norms.size()));
    if (i == 0) continue;
    const float norm = core[panel].stepNorms[static_cast<std::size_t>(i - 1)];
    sawSmallNorm = sawSmallNorm || (norm > 0 && norm < 5e-5f);
    MESSAGE(methods[panel] << ": core's norm " << norm << ", shown '" << line << "'");
    const std::string printed = text::formatNumber("%.3e", double(norm));
    CHECK_MESSAGE(line.size() >= printed.size(), line);
    CHECK_MESSAGE(line.compare(line.size() - printed.size(), printed.size(), printed) == 0, "the line should end with core's norm as %.3e: " << printed);
    if (norm > 0) CHECK(line.find("= 0.000e+00") == std::string::npos);
  }
  // The script reaches a norm below 5e-5 in at least one panel, the case the line once zeroed.
  CHECK(sawSmallNorm);
}

TEST_CASE("gui.bad_scene_file_exits_1") {
  const auto r = runApp(1, {"--scene", data("bad_scene.json"), "--frames", "2", "--screenshot", work("bad_scene.png").string()});
  CHECK_MESSAGE(r.err.find("bad_scene.json") != std::string::npos, "the error line should name the file: " << r.err);
  checkOneLineError(r);
}

TEST_CASE("gui.bad_script_exits_1") {
  const auto r = runApp(1, {"--frames", "2", "--script", data("bad.script"), "--screenshot", work("bad_script.png").string()});
  CHECK_MESSAGE(r.err.find("bad.script:2:") != std::string::npos, "the error line should say FILE:LINE: " << r.err);
  checkOneLineError(r);
}

TEST_CASE("gui.usage_errors_exit_2") {
  const std::vector<std::vector<std::string>> bad = {
      {"--frames", "2"},
      {"--script", data("bad.script")},
      {"--frames", "2", "--screenshot", work("usage.jpg").string()},
      {"--policy", "nonsense", "--frames", "2", "--screenshot", work("usage.png").string()},
      {"--size", "12", "--frames", "2", "--screenshot", work("usage.png").string()},
      {"--no-such-flag"},
  };
  for (const auto& args : bad) {
    std::string line;
    for (const std::string& a : args) line += " " + test::shellQuote(a);
    checkOneLineError(runApp(2, line));
  }
}

TEST_CASE("gui.xvfb_window_smoke") {
  if (skipWithoutXvfb("the real-window smoke test")) return;
  const fs::path window = work("window.png"), headlessPng = work("window.headless.png");
  fs::remove(window);
  runApp(0, quoted({"--window-frames", "5", "--screenshot", window.string()}), xvfbPrefix());
  REQUIRE(fs::exists(window));
  MESSAGE("window screenshot " << window.string() << " (" << fs::file_size(window) << " bytes)");
  // The headless path must draw the window's picture: 5 window frames vs the warm-up + 4 frames.
  runApp(0, {"--frames", "4", "--screenshot", headlessPng.string()});
  checkSamePicture(window, headlessPng, "the window and the headless run draw different pictures");
}

TEST_CASE("gui.xvfb_window_script_and_text_size") {
  // The real GLFW window driven by a script: the drag of the headless test, then Ctrl+= (text size
  // 115 %), which the window keeps in its own imgui.ini and the next run reads back.
  if (skipWithoutXvfb("the real-window test")) return;
  const fs::path config = work("window_script.config");
  fs::remove_all(config);
  const json state = dumpAfter(work("window_script.json"), quoted({"--window-frames", "12", "--script", data("window_drag_then_text_size.script"),
                                                                   "--screenshot", work("window_script.png").string()}),
                               xvfbPrefix(config));
  checkDragOf60Pixels(state);
  checkWorldIsCores(state, "chain");
  CHECK_MESSAGE(state.at("textSizePercent") == 115, "Ctrl+= should make the text size 115 %");
  CHECK(iniLine(config / "skewlab" / "imgui.ini", "TextSize") == "TextSize=115");
  const json again = dumpAfter(work("window_script.again.json"), quoted({"--window-frames", "2"}), xvfbPrefix(config));
  CHECK_MESSAGE(again.at("textSizePercent") == 115, "a second window run should start at the remembered 115 %");
}

TEST_CASE("gui.language_from_option_and_locale") {
  // --lang wins; without it the locale (LC_ALL, then LC_MESSAGES, then LANG; zh* -> Chinese). An
  // empty variable counts as unset.
  struct Run {
    const char *lcAll, *lcMessages, *lang, *want;
    std::vector<std::string> args;
  };
  const std::vector<Run> runs = {
      {"C.UTF-8", "", "", "en", {}},
      {"zh_CN.UTF-8", "", "", "zh", {}},
      {"", "", "zh_TW.UTF-8", "zh", {}},
      {"", "zh_CN.UTF-8", "en_US.UTF-8", "zh", {}},
      {"C", "zh_CN", "zh_CN", "en", {}},
      {"zh_CN.UTF-8", "", "", "en", {"--lang", "en"}},
      {"C", "", "", "zh", {"--lang", "zh"}},
  };
  int k = 0;
  for (const Run& run : runs) {
    const std::string env = std::string("env LC_ALL=") + test::shellQuote(run.lcAll) + " LC_MESSAGES=" +
                            test::shellQuote(run.lcMessages) + " LANG=" + test::shellQuote(run.lang);
    std::string args;
    for (const std::string& a : run.args) args += " " + test::shellQuote(a);
    CAPTURE(env);
    CAPTURE(args);
    const json state = dumpAfter(work("lang." + std::to_string(k++) + ".json"), args + quoted({"--frames", "1"}), env);
    CHECK(state.at("language") == run.want);
  }
  const auto r = runApp(2, {"--lang", "fr", "--frames", "1", "--dump-state", work("lang.fr.json").string()});
  CHECK_MESSAGE(r.err.find("--lang wants en or zh") != std::string::npos, "--lang fr should say what it takes: " << r.err);
  checkOneLineError(r);
}

TEST_CASE("gui.view_language_switches_live") {
  // View > Language > 简体中文 in a running app (headless): the dump says zh and the frame differs
  // from an English one; the window keeps the choice in imgui.ini and the next run starts in it.
  const fs::path zhPng = work("lang_live.png"), enPng = work("lang_live.en.png");
  const json state = dumpAfter(work("lang_live.json"), quoted({"--lang", "en", "--frames", "12", "--script", data("view_language_zh.script"),
                                                               "--screenshot", zhPng.string()}));
  CHECK_MESSAGE(state.at("language") == "zh", "View > Language > 简体中文 should switch to zh");
  runApp(0, {"--lang", "en", "--frames", "12", "--screenshot", enPng.string()});
  const headless::PngReadResult zh = readPngChecked(zhPng), en = readPngChecked(enPng);
  CHECK_MESSAGE(!test::compareToGolden(zh.image, en.image).passes(), "the switched frame should differ from an English one");
  if (skipWithoutXvfb("the remembered-language test")) return;
  const fs::path config = work("lang_live.config");
  fs::remove_all(config);
  (void)dumpAfter(work("lang_live.w.json"), quoted({"--window-frames", "12", "--script", data("view_language_zh.script")}),
                  xvfbPrefix(config, "LC_ALL=C"));
  CHECK(iniLine(config / "skewlab" / "imgui.ini", "Language") == "Language=zh");
  const json again = dumpAfter(work("lang_live.again.json"), quoted({"--window-frames", "2"}), xvfbPrefix(config, "LC_ALL=C"));
  CHECK_MESSAGE(again.at("language") == "zh", "a second window run (LC_ALL=C) should start in the remembered zh");
}

TEST_CASE("gui.every_lesson_renders_headless") {
  // Every row of the lesson registry opens with --lesson, draws its tab and its view headless, and
  // is the lesson the dump reports. --help lists every row; an unknown id is a usage error.
  const auto all = gui::allLessons();
  REQUIRE(!all.empty());
  const std::string help = runApp(0, {"--help"}).out;
  render::RgbaImage first;
  for (const gui::LessonModel* l : all) {
    const std::string id(l->id);
    CAPTURE(id);
    const fs::path png = work("lesson." + id + ".png");
    fs::remove(png);
    const json state = dumpAfter(work("lesson." + id + ".json"), quoted({"--lesson", id, "--frames", "2", "--screenshot", png.string()}));
    CHECK(state.at("lesson") == id);
    CHECK(!state.at("viewText").empty());
    REQUIRE(fs::exists(png));
    CHECK(help.find("\n  " + id + "  ") != std::string::npos);
    // A whole frame at the default size, and the lesson's own: it differs from the first lesson's.
    const render::RgbaImage image = readPngChecked(png).image;
    CHECK(image.width == 1280);
    CHECK(image.height == 720);
    if (l == all.front()) first = image;
    else CHECK(test::compareToGolden(image, first).differingPixels > 0);
  }
  const auto r = runApp(2, {"--lesson", "no-such-lesson", "--frames", "2", "--screenshot", work("lesson.png").string()});
  for (const gui::LessonModel* l : all) CHECK_MESSAGE(r.err.find(std::string(l->id)) != std::string::npos, "the message should list " << l->id);
  checkOneLineError(r);
}

TEST_CASE("gui.pseudo_locale_every_text_from_catalogue") {
  // In the pseudo-locale, every lesson's tab and view, split view, and a scripted tour of the
  // overlay, menus, a tooltip, a context menu and the popups: each text line ImGui drew must be
  // catalogue text or marked data (skewlab_gui_text_check says which line is neither).
  std::vector<std::string> runs;
  for (const gui::LessonModel* l : gui::allLessons()) runs.push_back(quoted({"--lesson", std::string(l->id), "--frames", "3"}));
  runs.push_back(quoted({"--split", "--frames", "3"}));
  runs.push_back(quoted({"--frames", "62", "--script", data("text_check_tour.script")}));
  runs.push_back(quoted({"--story", "--frames", "30", "--script", data("presenter_tour.script")}));
  int k = 0;
  for (const std::string& run : runs) {
    const fs::path log = work("catalogue." + std::to_string(k++) + ".txt");
    CAPTURE(run);
    runApp(0, run + quoted({"--text-log", log.string()}));
    // What the tour has in its text fields: the rename field holds the node's name, the path field
    // what the script typed.
    const auto check = test::runCommand(quoted({SKEWLAB_GUI_TEXT_CHECK, log.string(), "B", "no-such-file.json"}));
    MESSAGE(run << ": " << check.out);
    CHECK_MESSAGE(check.exitCode == 0, "text that bypassed the catalogue (log " << log.string() << "):\n" << check.err);
  }
}

namespace {

/// The story's step and presenter mode after a script (--frames 14).
void checkStoryState(const std::string& script, int expectStep, bool expectPresenting, std::initializer_list<std::string> extra) {
  CAPTURE(script);
  const json state = dumpAfter(work(script + ".json"), quoted(extra) + quoted({"--frames", "14", "--script", data(script)}));
  CHECK(state.at("story").at("step") == expectStep);
  CHECK(state.at("story").at("presenting") == expectPresenting);
  CHECK(state.at("story").at("steps") == lessons::storySteps().size());
  CHECK(state.at("lesson") == "story");
}

}  // namespace

TEST_CASE("gui.presenter_keys_step_through_the_story") {
  // --story starts presenter mode at step 1; → Space PageDown go on, PageUp ← go back, Esc leaves
  // (the story tab stays open); F5 in the panels starts it. The dump says where each run ended.
  checkStoryState("presenter_keys.script", 2, true, {"--story"});
  checkStoryState("presenter_keys_escape.script", 2, false, {"--story"});
  checkStoryState("presenter_f5.script", 2, true, {});
  // --step N starts there; the animating step keeps playing (B's rotation changes between runs).
  const json a = dumpAfter(work("story.a.json"), quoted({"--story", "--step", "4", "--frames", "2"}));
  const json b = dumpAfter(work("story.b.json"), quoted({"--story", "--step", "4", "--frames", "40"}));
  CHECK(a.at("story").at("step") == 4);
  CHECK(b.at("story").at("step") == 4);
  CHECK_MESSAGE(node(a, "B").at("rotation") != node(b, "B").at("rotation"), "B's rotation should move by itself");
  // Each frame draws core's world of the scene as it stands, under the policy it names.
  checkWorldIsCores(a, a.at("policy").get<std::string>());
  checkWorldIsCores(b, b.at("policy").get<std::string>());
  checkOneLineError(runApp(2, {"--story", "--step", "99", "--frames", "2", "--dump-state", work("story.c.json").string()}));
  checkOneLineError(runApp(2, {"--step", "2", "--frames", "2", "--dump-state", work("story.c.json").string()}));
}

TEST_CASE("render.app_abc_golden") { checkAppGolden("app-abc.png", "render.app_abc_golden", {"--lang", "en", "--scene", "abc"}); }

TEST_CASE("render.app_abc_zh_golden") { checkAppGolden("app-abc-zh.png", "render.app_abc_zh_golden", {"--lang", "zh", "--scene", "abc"}); }
