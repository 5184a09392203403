// app_command: argument parsing for `skewlab app` and the choice of host (window or headless).
// It does NOT draw or own GL state (app_host.hpp).
#include "gui/app_command.hpp"

#include "gui/app_host.hpp"
#include "gui/lessons/lesson.hpp"
#include "gui/panels.hpp"
#include "gui/presenter.hpp"
#include "lessons/story.hpp"

#include "cli/args.hpp"
#include "cli/scene_options.hpp"

#include <iostream>
#include <optional>

namespace skewlab::gui {

using lessons::storySteps;
using lessons::storyTitle;

std::string appCommandHelp() {
  std::string s =
      "usage: skewlab app [--scene abc|PATH] [--policy NAME] [--compare NAME] [--split] [--compare-all]\n"
      "                   [--lesson NAME] [--select NODE] [--set NODE.FIELD=VALUE]... [--play] [--story [--step N]]\n"
      "                   [--size WxH] [--text-size PERCENT] [--lang en|zh]\n"
      "                   [--frames N --screenshot FILE.png [--script FILE] [--dump-state FILE.json]]\n"
      "                   [--window-frames N [--screenshot FILE.png] [--script FILE]] [--benchmark-frames N]\n\n"
      "The interactive lesson app. Without --frames it opens a window (needs a display); with\n"
      "--frames it runs the same UI for N frames offscreen (OSMesa) and saves the last frame.\n\n"
      "  --scene SPEC          preset (" ;
  bool first = true;
  for (std::string_view n : presetNames()) { s += (first ? "" : ", ") + std::string(n); first = false; }
  s += ") or a scene JSON file; default abc\n"
       "  --policy NAME         " + cli::policyNamesJoined("|") + " (default: the first)\n"
       "  --compare NAME        the second policy (split view, dashed ghost)\n"
       "  --split               start in split view\n"
       "  --compare-all         start with every policy's result in small multiples\n"
       "  --lesson NAME         " + lessonIdsJoined("|") + " (default: " + std::string(allLessons().front()->id) + ")\n"
       "  --select NODE         the selected node (default: the second node, B in abc)\n"
       "  --set A=V             edit a parameter first, as in 'skewlab world --set'\n"
       "  --play                start the factor-chain lesson playing\n"
       "  --story               presenter mode on the story lesson (as F5): the view large, the narration\n"
       "                        under it; \u2192 / Space / PageDown next, \u2190 / PageUp previous, Esc leaves\n"
       "  --step N              with --story: start at step N (1-" + std::to_string(storySteps().size()) + ")\n"
       "  --size WxH            window size / headless image size (default 1280x720)\n"
       "  --text-size PERCENT   the panels' text, 100-130 (100: 15 px at 720 lines; the window\n"
       "                        otherwise uses View > Text size as imgui.ini remembers it)\n"
       "  --lang en|zh          the UI's language: English or Simplified Chinese (default: the window's\n"
       "                        View > Language as imgui.ini remembers it, else the locale: LC_ALL,\n"
       "                        LC_MESSAGES, LANG starting with zh -> Chinese; needs fonts-wqy-microhei)\n"
       "  --frames N            headless: run N frames (plus one warm-up frame)\n"
       "  --screenshot FILE     headless: PNG of the last frame (atomic write)\n"
       "  --script FILE         simulated input for --frames or --window-frames, one event per line, e.g.\n"
       "                          frame 2 mouse \"inspector/rotation-z\"\n"
       "                          frame 3 down left\n"
       "                          frame 5 mouse \"inspector/rotation-z\" 60 0\n"
       "                          frame 6 up left\n"
       "                          frame 8 key 2          (also: key s ctrl, text \"B2\", wheel -1)\n"
       "                          frame 9 quit           (the window's close button)\n"
       "                          frame 9 screenshot \"after.png\"   (the frame, once drawn)\n"
       "  --dump-state FILE     JSON of scene, policy, selection and world matrices after the last frame\n"
       "  --text-log FILE       headless: draw in the pseudo-locale (catalogue text \u27E6...\u27E7, data \u00AB...\u00BB)\n"
       "                        and write every text line the panels drew to FILE (the catalogue check)\n"
       "  --window-frames N     window: close after N frames (with --screenshot: save the last one)\n"
       "  --benchmark-frames N  window: no vsync, time N frames, print median and 99th percentile\n\n"
       "lessons (the tabs, in order):\n";
  for (const LessonModel* l : allLessons())
    s += "  " + std::string(l->id) + "  \t" + text::tr(l->title) + ": " + text::tr(l->help) + "\n";
  s += "\nstory steps (--story --step N; `skewlab render --story` writes one frame each):\n";
  for (int i = 0; i < static_cast<int>(storySteps().size()); ++i) s += "  " + storyTitle(i) + "\n";
  s += "\nkeys:\n";
  for (const ShortcutRow& r : shortcutTable()) s += "  " + std::string(text::tr(r.keys)) + "  \t" + text::tr(r.action) + "\n";
  return s;
}

int runAppCommand(std::vector<std::string> args) {
  cli::ArgCursor cursor(std::move(args));
  std::string sceneSpec = "abc", policy, compare, lesson, select;
  std::vector<std::string> sets;
  bool split = false, play = false, compareAll = false, story = false;
  std::optional<int> storyStep;
  std::string scriptPath;
  AppOptions options;
  bool sizeGiven = false;
  while (!cursor.done()) {
    if (cursor.flag("--help") || cursor.flag("-h")) {
      std::cout << appCommandHelp();
      return cli::kExitOk;
    }
    if (auto v = cursor.option("--scene")) sceneSpec = *v;
    else if (auto v = cursor.option("--policy")) policy = cli::checkPolicy(*v);
    else if (auto v = cursor.option("--compare")) compare = cli::checkPolicy(*v);
    else if (auto v = cursor.option("--lesson")) {
      if (!findLesson(*v)) throw cli::UsageError("unknown lesson \"" + *v + "\" (" + lessonIdsJoined(", ") + ")");
      lesson = *v;
    } else if (auto v = cursor.option("--select")) select = *v;
    else if (auto v = cursor.option("--set")) sets.push_back(*v);
    else if (cursor.flag("--split")) split = true;
    else if (cursor.flag("--compare-all")) compareAll = true;
    else if (cursor.flag("--play")) play = true;
    else if (cursor.flag("--story")) story = true;
    else if (auto v = cursor.option("--step"))
      storyStep = static_cast<int>(cli::parseInteger(*v, "--step", 1, static_cast<long long>(storySteps().size())));
    else if (auto v = cursor.option("--size")) {
      const cli::ImageSize size = cli::parseImageSize(*v, "--size");
      options.width = size.width;
      options.height = size.height;
      sizeGiven = true;
    } else if (auto v = cursor.option("--frames"))
      options.frames = static_cast<int>(cli::parseInteger(*v, "--frames", 1, 1000000));
    else if (auto v = cursor.option("--screenshot")) options.screenshot = *v;
    else if (auto v = cursor.option("--script")) scriptPath = *v;
    else if (auto v = cursor.option("--dump-state")) options.dumpState = *v;
    else if (auto v = cursor.option("--text-log")) options.textLog = *v;
    else if (auto v = cursor.option("--window-frames"))
      options.exitAfterFrames = static_cast<int>(cli::parseInteger(*v, "--window-frames", 1, 1000000));
    else if (auto v = cursor.option("--text-size"))
      options.textSizePercent = static_cast<int>(cli::parseInteger(*v, "--text-size", 100, 130));
    else if (auto v = cursor.option("--lang")) {
      options.language = text::parseLanguageName(*v);
      if (!options.language) throw cli::UsageError("--lang wants en or zh, not \"" + *v + "\"");
    } else if (auto v = cursor.option("--benchmark-frames"))
      options.benchmarkFrames = static_cast<int>(cli::parseInteger(*v, "--benchmark-frames", 1, 1000000));
    else throw cli::UsageError("unknown argument \"" + cursor.peek() + "\"");
  }
  (void)sizeGiven;
  if (storyStep && !story) throw cli::UsageError("--step N belongs to --story");
  const bool headless = options.frames > 0;
  if (headless && (options.exitAfterFrames > 0 || options.benchmarkFrames > 0))
    throw cli::UsageError("--frames (headless) cannot be combined with --window-frames or --benchmark-frames");
  if (!scriptPath.empty() && !headless && options.exitAfterFrames == 0)
    throw cli::UsageError("--script needs --frames N (headless) or --window-frames N (the window)");
  if (!options.screenshot.empty() && !headless && options.exitAfterFrames == 0)
    throw cli::UsageError("--screenshot needs --frames N (headless) or --window-frames N (window)");
  if (!options.textLog.empty() && !headless) throw cli::UsageError("--text-log needs --frames N (headless)");
  if (headless && options.screenshot.empty() && options.dumpState.empty() && options.textLog.empty())
    throw cli::UsageError("--frames needs --screenshot FILE.png, --dump-state FILE.json and/or --text-log FILE (nothing would be kept)");
  if (!options.screenshot.empty() && options.screenshot.extension() != ".png")
    throw cli::UsageError("--screenshot wants a .png file, not \"" + options.screenshot.string() + "\"");
  if (headless) options.screenshotAfterFrames.clear();
  else options.screenshotAfterFrames = options.screenshot;

  Scene scene = cli::resolveScene(sceneSpec);
  for (const std::string& s : sets) cli::applySet(scene, s);
  if (!scriptPath.empty()) {
    ScriptParseResult parsed = loadInputScript(scriptPath);
    if (!parsed.script) throw cli::InputError(parsed.error);
    options.script = std::move(parsed.script);
  }

  AppState state = makeInitialState(std::move(scene));
  state.language = text::languageFromEnvironment();  // imgui.ini (window) and --lang (hosts) come later
  if (sceneSpec != "abc" && !makePreset(sceneSpec)) state.scenePath = sceneSpec;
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
