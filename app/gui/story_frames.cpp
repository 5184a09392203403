// story_frames: `skewlab render --lesson story` (see story_frames.hpp): for each step, a fresh app state in
// presenter mode at that step, run through the headless host. A still is the step's animation run
// up to its handoutSeconds (in 1/30 s steps, so frame-coherent policies see the history they would
// on a projector), then held; an animation is the host's frames 1/fps apart from the step's start,
// pushed into headless/animation_writer.hpp's pipeline (the one `skewlab render` sequences use);
// a handout is headless/handout.hpp's page with the presenter frames as its images.
#include "gui/story_frames.hpp"

#include "gui/app_host.hpp"
#include "gui/presenter.hpp"
#include "lessons/story.hpp"

#include "cli/args.hpp"
#include "headless/render_command.hpp"
#include "encode/sequence_encoder.hpp"
#include "headless/animation_writer.hpp"
#include "headless/frame_languages.hpp"
#include "headless/handout.hpp"
#include "headless/headless_renderer.hpp"
#include "text/catalogue.hpp"
#include "text/phrase.hpp"

#include <skewlab/scene.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace skewlab::gui {

using lessons::storyMotionSeconds;
using lessons::storyNarration;
using lessons::storySteps;

namespace {

namespace fs = std::filesystem;

using StoryRenderOptions = headless::RenderRequest;

// Stills: a projector's frame. GIF, MP4 and handout: a README / slide sized presenter frame (its
// text scales with the height).
constexpr int kStillWidth = 1920, kStillHeight = 1080;
constexpr int kAnimationWidth = 960, kAnimationHeight = 540;
// The whole lesson as one animation: each step plays this long unless --frames says otherwise.
constexpr int kSecondsPerStep = 3;

std::string frameName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "story_%02d.png", index + 1);
  return name;
}

/// A fresh state presenting step `index`, its animation `seconds` in.
AppState storyStateAt(int index, float seconds) {
  AppState state = makeInitialState(*makePreset("abc"));
  lessons::presentStoryStepAt(state, index, seconds);
  return state;
}

AppOptions hostOptions(const StoryRenderOptions& o) {
  AppOptions options;
  options.width = o.width;
  options.height = o.height;
  options.language = text::currentLanguage();
  return options;
}

/// Step `index` as the presenter shows it at its handout moment, to `file`.
std::string renderStep(int index, const StoryRenderOptions& o, const fs::path& file) {
  AppState state = storyStateAt(index, storySteps()[static_cast<std::size_t>(index)].handoutSeconds);
  lessons::stateOf<lessons::StoryState>(state).paused = true;  // the handout holds the pose through the host's frames
  AppOptions options = hostOptions(o);
  options.frames = 2;
  options.screenshot = file;
  return runHeadless(state, options).error;
}

/// One loop of step `index`'s motion in frames at `fps` (1 when it does not move).
int loopFrames(int index, int fps) {
  AppState state = storyStateAt(index, 0.0f);
  return std::max(1, static_cast<int>(std::lround(storyMotionSeconds(state) * static_cast<float>(fps))));
}

/// `count` presenter frames of step `index`, 1/fps apart from its start, into `writer`.
std::string playStep(int index, const StoryRenderOptions& o, int count, int fps, headless::AnimationWriter& writer) {
  AppState state = storyStateAt(index, 0.0f);
  AppOptions options = hostOptions(o);
  options.frames = count;
  options.frameSeconds = 1.0f / static_cast<float>(fps);
  // A failed encoder stops the run; finish() then says why.
  options.onFrame = [&](const render::RgbaImage& image) { return writer.push(image); };
  return runHeadless(state, options).error;
}

/// Steps [first, last] into one animated file: `perStep` frames each (0: each step's own loop).
std::string writeAnimation(int first, int last, int perStep, const StoryRenderOptions& o, const fs::path& out) {
  encode::EncodeOptions encoding;
  encoding.fps = o.fps.value_or(encoding.fps);
  std::vector<int> counts;
  int total = 0;
  for (int i = first; i <= last; ++i) total += counts.emplace_back(perStep > 0 ? perStep : loopFrames(i, encoding.fps));
  headless::AnimationWriter writer;
  if (std::string error = writer.open(out, o.width, o.height, total, encoding, o.quiet); !error.empty()) return error;
  std::string error;
  for (int i = first; i <= last && error.empty(); ++i)
    error = playStep(i, o, counts[static_cast<std::size_t>(i - first)], encoding.fps, writer);
  return writer.finish(error);
}

/// The story as a handout page in the catalogue's current language (`tag`): each step's title,
/// narration (at its handout moment, as the picture shows it) and alt texts.
headless::HandoutPage storyHandoutPage(const std::string& tag) {
  using text::TextId;
  headless::HandoutPage page = headless::catalogueHandoutPage(tag);
  page.title = text::tr(TextId::handout_story_title);
  page.intro = text::tr(TextId::handout_story_intro);
  const auto steps = storySteps();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const AppState state = storyStateAt(static_cast<int>(i), steps[i].handoutSeconds);
    headless::HandoutStep step;
    step.title = text::tr(steps[i].title);
    step.narration = storyNarration(state);
    const std::string n = std::to_string(i + 1);
    step.pictureAlt = text::phrase(TextId::handout_story_picture_alt, n, step.title);
    step.animationAlt = text::phrase(TextId::handout_story_animation_alt, n, step.title);
    step.animated = storyMotionSeconds(state) > 0.0f;
    page.steps.push_back(std::move(step));
  }
  return page;
}

int writeStoryHandout(const StoryRenderOptions& o) {
  std::vector<headless::HandoutPage> pages;
  for (const std::string& tag : o.languages) {
    text::setLanguage(text::parseLanguageName(tag).value_or(text::Language::en));
    pages.push_back(storyHandoutPage(tag));
  }
  headless::HandoutOptions options;
  options.width = o.width;
  options.height = o.height;
  options.animation.fps = o.fps.value_or(headless::kHandoutFps);
  // Each page's images in its own language: the catalogue switched before the host draws them.
  const headless::HandoutImageWriter images = [&](const headless::HandoutPage& page, std::size_t s, const fs::path& picture,
                                                  const fs::path& animation) {
    headless::HeadlessResult r;
    text::setLanguage(text::parseLanguageName(page.language).value_or(text::Language::en));
    StoryRenderOptions one = o;
    one.fps = options.animation.fps;
    r.error = renderStep(static_cast<int>(s), one, picture);
    if (r && page.steps[s].animated) r.error = writeAnimation(static_cast<int>(s), static_cast<int>(s), 0, one, animation);
    return r;
  };
  if (const headless::HeadlessResult result = headless::writeHandout(images, pages, *o.html, options); !result)
    throw cli::InputError(result.error);
  if (!o.quiet) std::cout << (fs::path(*o.html) / "index.html").string() << "\n";
  return cli::kExitOk;
}

/// `render --lesson story` with a request the render command validated.
int runStoryRender(const headless::RenderRequest& o) {
  const int steps = static_cast<int>(storySteps().size());
  if (o.html) return writeStoryHandout(o);
  if (o.output && encode::formatForPath(*o.output)) {
    const int fps = o.fps.value_or(encode::EncodeOptions{}.fps);
    const std::string error = o.step ? writeAnimation(*o.step - 1, *o.step - 1, 0, o, *o.output)
                                     : writeAnimation(0, steps - 1, o.frames.value_or(kSecondsPerStep * fps), o, *o.output);
    if (!error.empty()) throw cli::InputError(error);
    if (!o.quiet) std::cout << *o.output << "\n";
    return cli::kExitOk;
  }
  if (o.output) {
    if (std::string error = renderStep(*o.step - 1, o, *o.output); !error.empty()) throw cli::InputError(error);
    if (!o.quiet) std::cout << *o.output << "\n";
    return cli::kExitOk;
  }
  if (std::string error = headless::prepareDirectory(*o.outDir); !error.empty()) throw cli::InputError(error);
  const int first = o.step ? *o.step - 1 : 0, last = o.step ? *o.step - 1 : steps - 1;
  for (int i = first; i <= last; ++i)
    if (std::string error = renderStep(i, o, fs::path(*o.outDir) / frameName(i)); !error.empty()) throw cli::InputError(error);
  if (!o.quiet) std::cout << (last - first + 1) << " frames in " << *o.outDir << "\n";
  return cli::kExitOk;
}

int storyStepCount() { return static_cast<int>(storySteps().size()); }

const std::array<headless::HostedLessonFrames, 1> kHosted{{
    {lessons::StoryState::kLessonId, storyStepCount, runStoryRender, kStillWidth, kStillHeight, kAnimationWidth, kAnimationHeight},
}};

}  // namespace

std::span<const headless::HostedLessonFrames> hostedLessonFrames() { return kHosted; }

}  // namespace skewlab::gui
