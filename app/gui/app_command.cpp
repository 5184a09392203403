// app_command: the flags of `skewlab app` (on cli::Parser) and the choice of host (window or headless).
// It does NOT draw or own GL state (app_host.hpp).
#include "gui/app_command.hpp"

#include "gui/app_host.hpp"
#include "gui/lessons/lesson.hpp"
#include "gui/panels.hpp"
#include "gui/presenter.hpp"
#include "lessons/story.hpp"

#include "cli/args.hpp"
#include "cli/parser.hpp"
#include "cli/scene_options.hpp"

#include <skewlab/policy.hpp>

#include <iostream>
#include <optional>

namespace skewlab::gui {

using lessons::storySteps;
using lessons::storyTitle;

namespace {

std::string appFooter() {
  std::string s = "lessons (the tabs, in order):\n";
  for (const LessonModel* l : allLessons())
    s += "  " + std::string(l->id) + "  \t" + text::tr(l->title) + ": " + text::tr(l->help) + "\n";
  s += "\nstory steps (--story --step N; `skewlab render --story` writes one frame each):\n";
  for (int i = 0; i < static_cast<int>(storySteps().size()); ++i) s += "  " + storyTitle(i) + "\n";
  s += "\nkeys:\n";
  for (const ShortcutRow& r : shortcutTable()) s += "  " + std::string(text::tr(r.keys)) + "  \t" + text::tr(r.action) + "\n";
  s.pop_back();  // the formatter ends the text
  return s;
}

}  // namespace

int runAppCommand(std::vector<std::string> args) {
  cli::SceneArguments given;
  std::string policy, compare, lesson, select;
  bool split = false, play = false, compareAll = false, story = false;
  std::optional<int> storyStep;
  std::string scriptPath, screenshot, dumpState, textLog;
  AppOptions options;
  cli::Parser parser("skewlab app",
                     "The interactive lesson app. Without --frames it opens a window (needs a display); with\n"
                     "--frames it runs the same UI for N frames offscreen (OSMesa) and saves the last frame.",
                     appFooter());
  cli::addSceneOptions(parser, given, cli::kSceneFlag | cli::kSetFlag);
  std::string policies = "the policy (default: the first):\n";
  std::size_t lineLength = 0;
  for (const auto& p : policyCatalog()) {
    if (lineLength > 0) {
      const bool wrap = lineLength + 1 + p.name.size() > 70;
      policies += wrap ? "\n" : " ";
      lineLength = wrap ? 0 : lineLength + 1;
    }
    policies += p.name;
    lineLength += p.name.size();
  }
  parser.addValue("--policy", [&](const std::string& v) { policy = cli::checkPolicy(v); }, policies, "NAME");
  parser.addValue("--compare", [&](const std::string& v) { compare = cli::checkPolicy(v); },
                  "the second policy (split view, dashed ghost)", "NAME");
  parser.addFlag("--split", split, "start in split view");
  parser.addFlag("--compare-all", compareAll, "start with every policy's result in small multiples");
  parser.addValue(
      "--lesson",
      [&](const std::string& v) {
        if (!findLesson(v)) throw cli::UsageError("unknown lesson \"" + v + "\" (" + lessonIdsJoined(", ") + ")");
        lesson = v;
      },
      lessonIdsJoined("|") + " (default: " + std::string(allLessons().front()->id) + ")", "NAME");
  parser.addText("--select", select, "the selected node (default: the second node, B in abc)", "NODE");
  parser.addFlag("--play", play, "start the factor-chain lesson playing");
  const CLI::Option* storyFlag =
      parser.addFlag("--story", story,
                     "presenter mode on the story lesson (as F5): the view large, the narration\n"
                     "under it; \u2192 / Space / PageDown next, \u2190 / PageUp previous, Esc leaves");
  const CLI::Option* stepOption = parser.addInteger("--step", storyStep, 1, static_cast<long long>(storySteps().size()),
                                                    "with --story: start at step N (1-" + std::to_string(storySteps().size()) + ")");
  parser.addValue(
      "--size",
      [&](const std::string& v) {
        const cli::ImageSize size = cli::parseImageSize(v, "--size");
        options.width = size.width;
        options.height = size.height;
      },
      "window size / headless image size (default 1280x720)", "WxH");
  parser.addInteger("--text-size", options.textSizePercent, 100, 130,
                    "the panels' text, 100-130 (100: 15 px at 720 lines; the window\n"
                    "otherwise uses View > Text size as imgui.ini remembers it)",
                    "PERCENT");
  parser.addValue(
      "--lang",
      [&](const std::string& v) {
        options.language = text::parseLanguageName(v);
        if (!options.language) throw cli::UsageError("--lang wants en or zh, not \"" + v + "\"");
      },
      "the UI's language: English or Simplified Chinese (default: the window's\n"
      "View > Language as imgui.ini remembers it, else the locale: LC_ALL,\n"
      "LC_MESSAGES, LANG starting with zh -> Chinese; needs fonts-wqy-microhei)",
      "en|zh");
  const CLI::Option* frames =
      parser.addInteger("--frames", options.frames, 1, 1000000, "headless: run N frames (plus one warm-up frame)");
  const CLI::Option* screenshotOption =
      parser.addText("--screenshot", screenshot, "headless: PNG of the last frame (atomic write)", "FILE");
  const CLI::Option* script = parser.addText("--script", scriptPath,
                                             "simulated input for --frames or --window-frames, one event per line, e.g.\n"
                                             "  frame 2 mouse \"inspector/rotation-z\"\n"
                                             "  frame 3 down left\n"
                                             "  frame 5 mouse \"inspector/rotation-z\" 60 0\n"
                                             "  frame 6 up left\n"
                                             "  frame 8 key 2          (also: key s ctrl, text \"B2\", wheel -1)\n"
                                             "  frame 9 quit           (the window's close button)\n"
                                             "  frame 9 screenshot \"after.png\"   (the frame, once drawn)",
                                             "FILE");
  const CLI::Option* dump = parser.addText(
      "--dump-state", dumpState, "JSON of scene, policy, selection and world matrices after the last frame", "FILE");
  const CLI::Option* textLogOption =
      parser.addText("--text-log", textLog,
                     "headless: draw in the pseudo-locale (catalogue text \u27E6...\u27E7, data \u00AB...\u00BB)\n"
                     "and write every text line the panels drew to FILE (the catalogue check)",
                     "FILE");
  const CLI::Option* windowFrames = parser.addInteger("--window-frames", options.exitAfterFrames, 1, 1000000,
                                                      "window: close after N frames (with --screenshot: save the last one)");
  const CLI::Option* benchmark = parser.addInteger("--benchmark-frames", options.benchmarkFrames, 1, 1000000,
                                                   "window: no vsync, time N frames, print median and 99th percentile");
  if (!parser.parse(std::move(args))) return cli::kExitOk;

  cli::needs(stepOption, {storyFlag}, "--step N belongs to --story");
  const std::string headlessOnly = "--frames (headless) cannot be combined with --window-frames or --benchmark-frames";
  cli::atMostOne({frames, windowFrames}, headlessOnly);
  cli::atMostOne({frames, benchmark}, headlessOnly);
  cli::needs(script, {frames, windowFrames}, "--script needs --frames N (headless) or --window-frames N (the window)");
  cli::needs(screenshotOption, {frames, windowFrames}, "--screenshot needs --frames N (headless) or --window-frames N (window)");
  cli::needs(textLogOption, {frames}, "--text-log needs --frames N (headless)");
  cli::needs(frames, {screenshotOption, dump, textLogOption},
             "--frames needs --screenshot FILE.png, --dump-state FILE.json and/or --text-log FILE (nothing would be kept)");
  const bool headless = cli::given(frames);
  options.screenshot = screenshot;
  options.dumpState = dumpState;
  options.textLog = textLog;
  if (!options.screenshot.empty() && options.screenshot.extension() != ".png")
    throw cli::UsageError("--screenshot wants a .png file, not \"" + options.screenshot.string() + "\"");
  if (headless) options.screenshotAfterFrames.clear();
  else options.screenshotAfterFrames = options.screenshot;

  Scene scene = cli::sceneFromArguments(given);
  if (!scriptPath.empty()) {
    ScriptParseResult parsed = loadInputScript(scriptPath);
    if (!parsed.script) throw cli::InputError(parsed.error);
    options.script = std::move(parsed.script);
  }

  AppState state = makeInitialState(std::move(scene));
  state.language = text::languageFromEnvironment();  // imgui.ini (window) and --lang (hosts) come later
  if (given.scene && !makePreset(*given.scene)) state.scenePath = *given.scene;
  if (!policy.empty()) state.policy = policy;
  if (!compare.empty()) state.comparePolicy = compare;
  state.splitView = split;
  state.compareAll = compareAll;
  if (!lesson.empty()) state.lesson = lesson;
  // --play, and a benchmark of a playable lesson: the playable lesson (the factor chain) playing.
  const LessonModel* playable = playableLesson();
  if (playable != nullptr && (play || (options.benchmarkFrames > 0 && currentLesson(state).id == playable->id))) {
    state.lesson = std::string(playable->id);
    playable->playPause(state);
  }
  if (!select.empty()) {
    const auto found = state.scene.hierarchy.find(select);
    if (!found) throw cli::UsageError("--select: no node named \"" + select + "\" in scene " + state.scene.name);
    state.selected = *found;
  }
  state.lessonTabRequested = true;
  if (story) {
    lessons::stateOf<lessons::StoryState>(state).step = storyStep.value_or(1) - 1;
    startPresenting(state);
  }

  const HostResult result = headless ? runHeadless(state, options) : runWindowed(state, options);
  if (!result.error.empty()) throw cli::InputError(result.error);
  return result.exitCode;
}

}  // namespace skewlab::gui
