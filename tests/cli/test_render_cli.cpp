// `skewlab render` from the outside: what it writes, and one-line errors for bad requests.
#include <doctest/doctest.h>

#include "lessons/lesson.hpp"
#include "run_process.hpp"

#include <skewlab/scene.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace {
skewlab::test::ProcessResult runSkewlab(const std::string& args) {
  return skewlab::test::runCommand(std::string(SKEWLAB_EXE) + " " + args);
}
std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("skewlab-render-cli-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
}  // namespace

TEST_CASE("render writes one PNG, or a numbered sequence for a sweep and a lesson") {
  const auto dir = scratch("ok");
  const auto one = runSkewlab("render --scene abc --compare chain,trs --size 320x180 --output " + (dir / "one.png").string());
  REQUIRE_MESSAGE(one.exitCode == 0, one.err);
  CHECK(std::filesystem::file_size(dir / "one.png") > 1000);
  const auto sweep = runSkewlab("render --mode decompose-temporal --sweep B.rotation.z=0:90:5 --size 320x180 --quiet --out " + (dir / "sweep").string());
  REQUIRE_MESSAGE(sweep.exitCode == 0, sweep.err);
  for (int i = 0; i < 5; ++i) CHECK(std::filesystem::exists(dir / "sweep" / ("frame_000" + std::to_string(i) + ".png")));
  CHECK_FALSE(std::filesystem::exists(dir / "sweep" / "frame_0005.png"));
  const auto lesson = runSkewlab("render --lesson factor-chain --frames 4 --size 320x180 --quiet --out " + (dir / "lesson").string());
  REQUIRE_MESSAGE(lesson.exitCode == 0, lesson.err);
  CHECK(std::filesystem::exists(dir / "lesson" / "frame_0003.png"));
  int temps = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) temps += e.path().string().find(".tmp-") != std::string::npos;
  CHECK(temps == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("render: bad requests are one line and a non-zero exit, and write nothing") {
  const auto dir = scratch("bad");
  struct Case {
    std::string args;
    int exitCode;
    std::string expected;
  };
  const std::string out = " --output " + (dir / "x.png").string();
  const std::vector<Case> cases{
      {"render --scene abc", 2, "say where to write"},
      {"render --size 0x720" + out, 2, "out of range"},
      {"render --size -5x720" + out, 2, "out of range"},
      {"render --size 1280" + out, 2, "expected WxH"},
      {"render --size 60000x60000" + out, 1, ""},
      {"render --lesson dance" + out, 2, "unknown lesson \"dance\""},
      {"render --mode wobble" + out, 2, "unknown mode \"wobble\""},
      {"render --compare chain,nope" + out, 2, "unknown mode \"nope\""},
      {"render --scene nowhere" + out, 2, "unknown scene \"nowhere\""},
      {"render --lesson factor-chain --node Z" + out, 2, "no node \"Z\""},
      {"render --lesson factor-chain --at 7" + out, 2, "from 0 to 5"},
      {"render --sweep B.rotation.z=0:90:3" + out, 2, "use --out DIR"},
      {"render --output /proc/nonexistent/dir/x.png", 1, "/proc/nonexistent/dir"},
      {"render --sweep B.rotation.z=0:90:3 --output /proc/nonexistent/dir/x.gif", 1, "/proc/nonexistent/dir"},
      {"render --sweep B.rotation.z=0:90:3 --output /proc/nonexistent/dir/x.mp4", 1, "/proc/nonexistent/dir"},
      {"render --sweep B.rotation.z=0:90:3 --output " + (dir / "x.bmp").string(), 2, "expected a .png, .gif or .mp4 file name"},
      {"render --sweep B.rotation.z=0:90:3 --fps 0 --output " + (dir / "x.gif").string(), 2, "--fps"},
      {"render --sweep B.rotation.z=0:90:3 --fps 60 --output " + (dir / "x.gif").string(), 2, "a GIF takes 1 to 50"},
      {"render --sweep B.rotation.z=0:90:3 --loop 2 --output " + (dir / "x.mp4").string(), 2, "an MP4 has no loop count"},
      {"render --sweep B.rotation.z=0:90:3 --fps 20 --out " + (dir / "d").string(), 2, "--fps belongs to --output FILE.gif or FILE.mp4"},
      {"render --pingpong" + out, 2, "--pingpong needs a sequence"},
      {"render --frames 3" + out, 2, "--frames belongs to --lesson ID"},
      {"render --step 2" + out, 2, "--step N belongs to a lesson drawn by the app"},
      {"render --lesson polar --at 99" + out, 2, "--at takes a lesson time from 0 to"},
      {"render --lesson factor-chain --lang fr --html " + (dir / "h").string(), 2, "no \"fr\" in the catalogue"},
      {"render --lang en,zh" + out, 2, "--lang takes one language for frames"},
      {"render --lesson factor-chain --at 2 --html " + (dir / "h").string(), 2, "--html and --at cannot be combined"},
      {"render --lesson factor-chain --out " + (dir / "d").string() + " --html " + (dir / "h").string(), 2, "give one of"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const auto r = runSkewlab(c.args);
    CHECK(r.exitCode == c.exitCode);
    CHECK_MESSAGE(r.err.find(c.expected) != std::string::npos, r.err);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

// A write that fails part-way (the file-size limit stands in for a full disk: write() returns
// EFBIG, as it returns ENOSPC on a full one) must leave nothing under the final name and no temp
// file: the GIF is written at the end through the atomic writer, the MP4 streams into a temp file
// from the first frame, so its limit is hit while frames are still rendering.
TEST_CASE("render: a disk that fills up mid-sequence leaves no GIF or MP4 under the final name, and says so") {
  const auto dir = scratch("full");
  for (const std::string name : {"x.gif", "x.mp4"}) {
    CAPTURE(name);
    const auto target = dir / name;
    const auto r = skewlab::test::runCommand("sh -c " + skewlab::test::shellQuote("trap '' XFSZ; ulimit -f 16; exec " +
                                             std::string(SKEWLAB_EXE) + " render --sweep B.rotation.z=0:90:40 --size 320x180 --quiet --output " +
                                             target.string()));
    CHECK(r.exitCode == 1);
    CHECK_MESSAGE(r.err.find("cannot write " + target.string()) != std::string::npos, r.err);
    CHECK_MESSAGE(r.err.find("too large") != std::string::npos, r.err);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(target));
  }
  CHECK(std::filesystem::is_empty(dir));  // no temp file either
  std::filesystem::remove_all(dir);
}

TEST_CASE("render: a sweep, a lesson and a compare to GIF and MP4 exit 0 and leave exactly the named file") {
  const auto dir = scratch("anim");
  const std::vector<std::string> cases{
      "--sweep B.rotation.z=0:90:3 --size 128x72 --output " + (dir / "s.gif").string(),
      "--lesson factor-chain --frames 3 --size 128x72 --output " + (dir / "l.mp4").string(),
      "--compare chain,trs --sweep B.rotation.z=0:90:3 --pingpong --size 256x72 --output " + (dir / "c.GIF").string(),
  };
  for (const auto& c : cases) {
    const auto r = runSkewlab("render " + c);
    CHECK_MESSAGE(r.exitCode == 0, c << ": " << r.err);
  }
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"c.GIF", "l.mp4", "s.gif"});
}

TEST_CASE("render --story writes one 1920x1080 PNG per step, or one step with --step N --output") {
  const auto dir = scratch("story");
  // How many steps there are: `skewlab app --help` lists them ("story steps ...:", one line each).
  const auto help = runSkewlab("app --help");
  REQUIRE(help.exitCode == 0);
  const std::size_t at = help.out.find("story steps");
  REQUIRE(at != std::string::npos);
  int steps = 0;
  for (std::size_t line = help.out.find('\n', at); line != std::string::npos && help.out.compare(line + 1, 2, "  ") == 0;
       line = help.out.find('\n', line + 1))
    ++steps;
  CHECK(steps >= 9);
  const auto all = runSkewlab("render --story --out " + (dir / "all").string());
  REQUIRE_MESSAGE(all.exitCode == 0, all.err);
  CHECK(all.out.find(std::to_string(steps) + " frames") != std::string::npos);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "all")) files += e.path().extension() == ".png";
  CHECK(files == steps);
  char last[32];
  std::snprintf(last, sizeof last, "story_%02d.png", steps);
  CHECK(std::filesystem::exists(dir / "all" / "story_01.png"));
  CHECK(std::filesystem::exists(dir / "all" / last));
  // A PNG's IHDR holds width and height (big-endian) at bytes 16..23.
  std::ifstream png(dir / "all" / "story_01.png", std::ios::binary);
  unsigned char header[24] = {};
  png.read(reinterpret_cast<char*>(header), sizeof header);
  CHECK(((header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19]) == 1920);
  CHECK(((header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23]) == 1080);

  const auto one = runSkewlab("render --story --step 2 --size 960x540 --quiet --output " + (dir / "two.png").string());
  REQUIRE_MESSAGE(one.exitCode == 0, one.err);
  CHECK(std::filesystem::file_size(dir / "two.png") > 1000);

  const std::vector<std::pair<std::string, std::string>> bad{
      {"render --story", "say where to write"},
      {"render --story --output " + (dir / "x.png").string(), "add --step N"},
      {"render --story --step 0 --out " + (dir / "x").string(), "--step"},
      {"render --story --step 99 --out " + (dir / "x").string(), "--step"},
      {"render --story --mode chain --out " + (dir / "x").string(), "unsupported argument \"--mode\""},
      {"render --story --output " + (dir / "x.webm").string(), ".png, .gif or .mp4"},
      {"render --story --lang en,zh --output " + (dir / "x.gif").string(), "a list only with --html"},
      {"render --story --lang xx --output " + (dir / "x.gif").string(), "no \"xx\" in the catalogue"},
      {"render --story --frames 2 --step 1 --output " + (dir / "x.gif").string(), "--frames N (frames per step)"},
      {"render --story --fps 2 --out " + (dir / "x").string(), "--fps belongs to"},
      {"render --story --fps 60 --output " + (dir / "x.gif").string(), "a GIF takes 1 to 50"},
      {"render --story --step 2 --html " + (dir / "x").string(), "drop --step"},
      {"render --story --out " + (dir / "x").string() + " --html " + (dir / "y").string(), "give one of"},
  };
  for (const auto& c : bad) {  // not a structured binding: clang 14 cannot capture one in CAPTURE's lambda
    CAPTURE(c.first);
    const auto r = runSkewlab(c.first);
    CHECK(r.exitCode == 2);
    CHECK(r.err.find(c.second) != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(dir / "x.png"));
  CHECK_FALSE(std::filesystem::exists(dir / "x.gif"));
  CHECK_FALSE(std::filesystem::exists(dir / "x"));
  CHECK_FALSE(std::filesystem::exists(dir / "y"));
  std::filesystem::remove_all(dir);
}

namespace {
// A PNG's IHDR holds width and height (big-endian) at bytes 16..23.
std::pair<int, int> pngSize(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  const auto word = [&](int at) { return (b[at] << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3]; };
  return {word(16), word(20)};
}
}  // namespace

// The registry is the list: a lesson added to it is rendered here without this test naming it.
TEST_CASE("render --lesson ID: every lesson of the registry renders a PNG, a sequence over its motion, and a handout") {
  const auto dir = scratch("every-lesson");
  for (const skewlab::lessons::LessonModel* lesson : skewlab::lessons::allLessons()) {
    const std::string id(lesson->id);
    CAPTURE(id);
    const bool hosted = id == "story";  // drawn by the app's presenter mode: one PNG per step
    const auto png = dir / (id + ".png");
    const auto r = runSkewlab("render --lesson " + id + (hosted ? " --step 1" : " --at 0") + " --size 320x180 --quiet --output " + png.string());
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    CHECK(pngSize(png) == std::pair{320, 180});
    if (hosted) continue;  // its sequences and handout: animation_tests.cpp, handout_browser_test.cpp
    // A lesson that moves spreads --frames over one pass of its motion; a still lesson is one frame.
    skewlab::lessons::Workspace w;
    skewlab::lessons::initWorkspace(w, *skewlab::makePreset("abc"));
    skewlab::lessons::evaluate(w);
    const bool moves = skewlab::lessons::lessonDuration(*lesson, w) > 0.0f;
    const auto seq = dir / (id + "-frames");
    const auto s = runSkewlab("render --lesson " + id + " --frames 3 --size 160x90 --quiet --out " + seq.string());
    REQUIRE_MESSAGE(s.exitCode == 0, s.err);
    CHECK(std::filesystem::exists(seq / "frame_0000.png"));
    CHECK(std::filesystem::exists(seq / "frame_0002.png") == moves);
    CHECK_FALSE(std::filesystem::exists(seq / "frame_0003.png"));
    const auto html = dir / (id + "-handout");
    const auto h = runSkewlab("render --lesson " + id + " --frames 4 --size 160x90 --quiet --html " + html.string());
    REQUIRE_MESSAGE(h.exitCode == 0, h.err);
    CHECK(std::filesystem::exists(html / "index.html"));
    CHECK(std::filesystem::exists(html / "en" / "step-1.png"));
  }
  // The scene itself (no --lesson) has a handout too: one step, its caption and matrix lines as words.
  const auto scene = runSkewlab("render --scene abc --mode chain --size 160x90 --quiet --lang en --html " + (dir / "scene").string());
  REQUIRE_MESSAGE(scene.exitCode == 0, scene.err);
  std::ifstream page(dir / "scene" / "index.html");
  const std::string text((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  CHECK(text.find("abc") != std::string::npos);
  CHECK(text.find("126.0") != std::string::npos);  // B's angle under chain, as describeScene's line prints it
  std::filesystem::remove_all(dir);
}
