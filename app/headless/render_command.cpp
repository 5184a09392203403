#include "headless/render_command.hpp"

#include "encode/sequence_encoder.hpp"
#include "headless/frame_languages.hpp"
#include "headless/handout.hpp"
#include "headless/headless_renderer.hpp"
#include "lessons/lesson.hpp"
#include "render/describe_scene.hpp"
#include "render/renderer.hpp"
#include "text/number_format.hpp"
#include "text/phrase.hpp"

#include <cli/args.hpp>
#include <cli/parser.hpp>
#include <cli/report.hpp>
#include <cli/scene_options.hpp>

#include <skewlab/policy.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>

namespace skewlab::headless {
namespace {

using cli::UsageError;
using Frames = std::vector<std::vector<render::FrameDesc>>;

// The comparison grid's limit: 2 rows of 3 (render/renderer.hpp's panelGrid).
constexpr std::size_t kMaxComparePanels = 6;
// A lesson's sequence when --frames is not given.
constexpr int kDefaultLessonFrames = 61;

const HostedLessonFrames* hostedFor(const RenderRequest& o, std::span<const HostedLessonFrames> hosted) {
  if (!o.lesson) return nullptr;
  for (const HostedLessonFrames& h : hosted)
    if (h.lessonId == *o.lesson) return &h;
  return nullptr;
}

// ---- The one parser: every flag defined once (cli::Parser, CLI11), its help line generated.

std::string fpsText(encode::FpsRange r) { return std::to_string(r.min) + "-" + std::to_string(r.max); }

const char* const kRenderHeader =
    "Renders frames headlessly (OSMesa, no display needed) to PNG, GIF or MP4, or a handout page: the\n"
    "world grid, each node's rectangle, its basis arrows and the x/y angle core computed, a caption and\n"
    "the matrices. The frames come from one source: the scene, a --sweep of it, or a lesson (--lesson\n"
    "ID); every output works for every source.";

std::string renderFooter(std::span<const HostedLessonFrames> hosted) {
  std::string drawnByApp;
  for (const HostedLessonFrames& h : hosted) drawnByApp += (drawnByApp.empty() ? "" : ", ") + std::string(h.lessonId);
  return "A lesson drawn by the app's presenter mode (" + (drawnByApp.empty() ? std::string("none") : drawnByApp) +
         "): one 1920x1080 frame per step (DIR/story_01.png ...),\n"
         "--step N one step; --output F.gif|.mp4: the whole lesson, --frames N per step (default 3 s), or with\n"
         "--step N one loop of that step's motion; --html DIR: its handout page (GIF, MP4, HTML: 960x540).\n\n"
         "Files are written to a temp name and renamed, so no truncated file is ever left under the final name.";
}

/// Parses into `o`; false when --help was printed.
bool parse(std::vector<std::string> args, RenderRequest& o, std::span<const HostedLessonFrames> hosted) {
  cli::Parser parser("skewlab render", kRenderHeader, renderFooter(hosted));
  cli::SceneArguments scene;
  std::vector<std::pair<std::string, const CLI::Option*>> flags;
  const auto note = [&](const std::string& flag, const CLI::Option* option) { flags.emplace_back(flag, option); };
  cli::addSceneOptions(parser, scene, cli::kSceneFlag | cli::kModeFlag | cli::kSetFlag | cli::kSweepFlag);
  for (const char* flag : {"--scene", "--mode", "--set", "--sweep"}) note(flag, parser.option(flag));
  note("--compare", parser.addValue(
                        "--compare",
                        [&](const std::string& v) {
                          o.compare.clear();
                          for (auto name : cli::split(v, ',')) o.compare.push_back(cli::checkPolicy(cli::trim(name)));
                          if (o.compare.size() > kMaxComparePanels)
                            throw UsageError("--compare takes at most " + std::to_string(kMaxComparePanels) + " policies, got " +
                                             std::to_string(o.compare.size()));
                        },
                        "up to 6 policies in one frame, each panel captioned (e.g. chain,trs): up to 3 side by\n"
                        "side, more in a 2x3 grid captioned with each policy's engine, setting and B's x/y angle\n"
                        "(default size 1920x1080 then)",
                        "P1,P2,..."));
  note("--ghost", parser.addValue("--ghost", [&](const std::string& v) { o.ghost = cli::checkPolicy(v); },
                                  "draw each node under policy P as a dashed ghost (e.g. --mode chain --ghost trs)", "P"));
  note("--lesson", parser.addValue(
                       "--lesson",
                       [&](const std::string& v) {
                         if (lessons::findLesson(v) == nullptr)
                           throw UsageError("unknown lesson \"" + v + "\" (" + lessons::lessonIdsJoined(", ") + ")");
                         o.lesson = v;
                       },
                       "a lesson of the app (" + lessons::lessonIdsJoined(", ") + ") on the scene under --mode,\n"
                       "showing --node (default B): --frames N (default 61) spread over one pass of its motion\n"
                       "(the factor chain: I -> Uᵀ -> K·Uᵀ -> S -> Q·S = X -> T·X, lesson time 0..5; polar: one frame\n"
                       "per iterate), or --at T, one frame at lesson time T; a lesson that does not move is one frame",
                       "ID"));
  bool story = false;
  note("--story", parser.addFlag("--story", story, "the same as --lesson story"));
  note("--node", parser.addText("--node", o.node, "with --lesson: the node shown (default B)", "NAME"));
  note("--frames", parser.addInteger("--frames", o.frames, 1, 100000, "with --lesson: the sequence's length (story: frames per step)"));
  note("--at", parser.addValue("--at", [&](const std::string& v) { o.at = cli::parseNumber(v, "--at"); },
                               "with --lesson: one frame at lesson time T", "T"));
  note("--step", parser.addInteger("--step", o.step, 1, 1000, "with a lesson drawn by the app: that step only (1-based)"));
  note("--size", parser.addValue(
                     "--size",
                     [&](const std::string& v) {
                       const cli::ImageSize size = cli::parseImageSize(v, "--size");
                       o.width = size.width;
                       o.height = size.height;
                       o.sizeGiven = true;
                     },
                     "pixels (default 1280x720); sizes scale, so 3840x2160 is a sharper 1280x720", "WxH"));
  note("--output", parser.addText("--output", o.output,
                                  "F.png: one frame; F.gif or F.mp4: the whole sequence (any sweep, lesson, compare) as\n"
                                  "one animation, encoded while the frames render. GIF: one palette, no dithering, loops\n"
                                  "forever; MP4: H.264 yuv420p (+faststart, odd sizes padded by one pixel)",
                                  "F"));
  note("--out", parser.addText("--out", o.outDir, "frames as DIR/frame_0000.png ...", "DIR"));
  note("--html", parser.addText("--html", o.html,
                                "DIR/index.html, a handout page: a lesson's steps, each with its narration, a picture\n"
                                "(PNG) and an animation (GIF); the factor chain's in words of its own, other lessons and\n"
                                "scenes in their frames' captions and lines; --size default 640x360, --fps default 12,\n"
                                "--frames (default 61) shared among the steps",
                                "DIR"));
  note("--fps", parser.addInteger("--fps", o.fps, encode::kAnyFps.min, encode::kAnyFps.max,
                                  "frames per second of a GIF (" + fpsText(encode::kGifFps) + ") or MP4 (" + fpsText(encode::kMp4Fps) +
                                      "), default " + std::to_string(encode::EncodeOptions{}.fps)));
  note("--loop", parser.addInteger("--loop", o.loop, 0, 65535, "a GIF plays N times (default 0: forever)"));
  note("--pingpong", parser.addFlag("--pingpong", o.pingpong, "the sequence plays forward, then back (for sweeps that should swing back)"));
  note("--lang", parser.addValue(
                     "--lang",
                     [&](const std::string& v) {
                       if (std::string error = parseLanguageTags(v, o.languages); !error.empty()) throw UsageError(error);
                     },
                     "captions in English or Simplified Chinese (default: the locale, LC_ALL / LC_MESSAGES /\n"
                     "LANG starting with zh -> Chinese; needs fonts-wqy-microhei); with --html a list (en,zh):\n"
                     "one handout page per language",
                     "en|zh|LIST"));
  note("--quiet", parser.addFlag("--quiet", o.quiet, "no progress bar"));
  if (!parser.parse(std::move(args))) return false;
  o.sceneSpec = scene.scene.value_or("abc");
  o.mode = scene.mode;
  o.sets = scene.sets;
  o.sweep = scene.sweep;
  if (story) o.lesson = "story";
  for (const auto& [flag, option] : flags)
    if (cli::given(option)) o.given.push_back(flag);
  return true;
}

// ---- The one validator (flags that contradict each other or the source, before any work).

std::optional<encode::SequenceFormat> animatedFormat(const RenderRequest& o) {
  return o.output ? encode::formatForPath(*o.output) : std::nullopt;
}

void validateOutput(const RenderRequest& o) {
  if ((o.output ? 1 : 0) + (o.outDir ? 1 : 0) + (o.html ? 1 : 0) > 1)
    throw UsageError("give one of --output FILE, --out DIR or --html DIR");
  if (!o.output && !o.outDir && !o.html)
    throw UsageError("say where to write: --output FILE.png|.gif|.mp4, --out DIR or --html DIR");
  const std::optional<encode::SequenceFormat> animated = animatedFormat(o);
  if (o.output) {
    std::string ext = std::filesystem::path(*o.output).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!animated && ext != ".png")
      throw UsageError("--output \"" + *o.output + "\": expected a .png, .gif or .mp4 file name");
  }
  if (o.fps && !animated && !o.html) throw UsageError("--fps belongs to --output FILE.gif or FILE.mp4 (or --html)");
  if (o.loop && !animated && !o.html) throw UsageError("--loop belongs to --output FILE.gif (or --html)");
  if (o.loop && animated == encode::SequenceFormat::mp4) throw UsageError("--loop: an MP4 has no loop count (players loop it)");
  if (o.fps && (animated || o.html))  // a handout's animations are GIFs
    if (std::string why = encode::fpsProblem(animated.value_or(encode::SequenceFormat::gif), *o.fps); !why.empty()) throw UsageError(why);
  if (o.pingpong && o.html) throw UsageError("--pingpong and --html cannot be combined");
  if (o.languages.size() > 1 && !o.html) throw UsageError("--lang takes one language for frames (a list only with --html)");
}

// A lesson another host draws takes only the flags it can honour.
void validateHosted(RenderRequest& o, const HostedLessonFrames& h) {
  static constexpr std::array<std::string_view, 11> kAccepted{"--lesson", "--story", "--step", "--out",  "--output", "--html",
                                                              "--size",   "--fps",   "--frames", "--lang", "--quiet"};
  for (const std::string& flag : o.given)
    if (std::find(kAccepted.begin(), kAccepted.end(), flag) == kAccepted.end())
      throw UsageError("--lesson " + *o.lesson + ": unsupported argument \"" + flag + "\"");
  const int steps = h.stepCount();
  if (o.step && *o.step > steps) throw UsageError("--step " + std::to_string(*o.step) + " is out of range [1, " + std::to_string(steps) + "]");
  const bool animated = animatedFormat(o).has_value();
  if (o.output && !animated && !o.step)
    throw UsageError("--output FILE.png writes one step: add --step N (1-" + std::to_string(steps) + "), or write FILE.gif / FILE.mp4");
  if (o.frames && !(animated && !o.step))
    throw UsageError("--frames N (frames per step) belongs to the whole lesson as --output FILE.gif or FILE.mp4");
  if (o.html && o.step) throw UsageError("--html writes every step: drop --step");
  if (!o.sizeGiven) {
    const bool small = animated || o.html;
    o.width = small ? h.animationWidth : h.stillWidth;
    o.height = small ? h.animationHeight : h.stillHeight;
  }
}

void validateDrawn(RenderRequest& o) {
  if (o.step) throw UsageError("--step N belongs to a lesson drawn by the app (--lesson story)");
  if (o.html && o.at) throw UsageError("--html and --at cannot be combined (the handout shows every step)");
  if (o.lesson && o.sweep) throw UsageError("--lesson and --sweep cannot be combined");
  if (o.lesson && !o.compare.empty()) throw UsageError("--lesson and --compare cannot be combined");
  if (!o.lesson && (o.at || o.node)) throw UsageError("--at and --node belong to --lesson ID");
  if (!o.lesson && o.frames) throw UsageError("--frames belongs to --lesson ID (a sweep's length is its STEPS)");
  if (!o.sizeGiven && o.html) o.width = 640, o.height = 360;
  if (!o.sizeGiven && o.compare.size() > static_cast<std::size_t>(render::kPanelsInOneRow)) o.width = 1920, o.height = 1080;
}

// ---- Frame sources.

// One policy object per panel, kept across the frames of a sweep (temporal policies carry state).
struct PanelPolicy {
  std::string name;
  std::unique_ptr<InheritancePolicy<float>> policy;
  std::unique_ptr<InheritancePolicy<float>> ghost;
};

// "B rotation z = 38.0°": the swept value as the sweep gives it (sign kept, one decimal).
std::string parameterCaption(const cli::SweepSpec& sweep, double value) {
  const bool angle = sweep.parameter.field == "rotation";
  return text::phrase(angle ? text::TextId::render_caption_parameter_angle : text::TextId::render_caption_parameter,
                      sweep.parameter.node, sweep.parameter.field, sweep.parameter.component, text::printFixed(value, 1));
}

// The scene frames of one step: a panel per policy.
std::vector<render::FrameDesc> scenePanels(const Scene& scene, std::vector<PanelPolicy>& panels, const RenderRequest& o,
                                           const std::string& parameterText) {
  std::vector<render::FrameDesc> out;
  for (auto& p : panels) {
    const WorldMatrices<float> world = p.policy->evaluate(scene.hierarchy);
    std::optional<WorldMatrices<float>> ghostWorld;
    if (p.ghost) ghostWorld = p.ghost->evaluate(scene.hierarchy);
    render::SceneDescription description;
    description.sceneName = scene.name;
    description.policyName = p.name;
    description.parameterText = parameterText;
    description.ghostWorld = ghostWorld ? &*ghostWorld : nullptr;
    description.ghostPolicyName = o.ghost.value_or("");
    out.push_back(render::describeScene(scene.hierarchy, world, description));
    if (panels.size() > static_cast<std::size_t>(render::kPanelsInOneRow))
      out.back().caption = render::comparePanelCaption(scene.hierarchy, world, p.name, parameterText);
  }
  return out;
}

/// The scene (or a sweep of it): a frame per sweep step, a panel per policy.
Frames sceneFrames(Scene scene, const RenderRequest& o) {
  const std::string mode = cli::effectiveMode(o.mode, scene);
  std::optional<cli::SweepSpec> sweep;
  if (o.sweep) sweep = cli::parseSweep(*o.sweep, scene);
  std::vector<PanelPolicy> panels;
  for (const auto& name : o.compare.empty() ? std::vector<std::string>{mode} : o.compare)
    panels.push_back({name, cli::makeScenePolicy(scene, name), o.ghost ? cli::makeScenePolicy(scene, *o.ghost) : nullptr});
  Frames frames;
  for (int step = 0; step < (sweep ? sweep->steps : 1); ++step) {
    std::string parameter;
    if (sweep) {
      cli::setParameter(scene, sweep->parameter, {sweep->valueAt(step)});
      parameter = parameterCaption(*sweep, sweep->valueAt(step));
    }
    frames.push_back(scenePanels(scene, panels, o, parameter));
  }
  return frames;
}

/// A lesson of the registry on the scene: its workspace set up (policy, node), evaluated.
struct LessonSource {
  const lessons::LessonModel* lesson = nullptr;
  lessons::Workspace workspace;
  float duration = 0.0f;  // lesson time of one pass (0: a still)

  /// The lesson at time t: its own headless frame (nothing more to frame), else its view (panels
  /// and the frames its camera must also fit).
  lessons::LessonView viewAt(float t) {
    if (lesson->motion.seek != nullptr) lesson->motion.seek(workspace, t);
    lessons::evaluate(workspace);
    if (lesson->motion.describeFrame != nullptr) return {lesson->motion.describeFrame(workspace, t), {}};
    return lessons::describeCurrentView(workspace);
  }
  std::vector<render::FrameDesc> frameAt(float t) { return viewAt(t).panels; }
};

LessonSource openLessonSource(Scene scene, const RenderRequest& o) {
  LessonSource s;
  s.lesson = lessons::findLesson(*o.lesson);
  lessons::Workspace& w = s.workspace;
  const std::string mode = cli::effectiveMode(o.mode, scene);
  lessons::initWorkspace(w, std::move(scene));
  w.policy = mode;
  const std::string node = o.node.value_or("B");
  if (const auto found = w.scene.hierarchy.find(node)) w.selected = *found;
  else if (o.node) throw UsageError("--node: no node \"" + node + "\" in scene " + w.scene.name);
  lessons::openLesson(w, s.lesson->id);
  lessons::evaluate(w);
  if (w.selection.valid && w.selection.decomposition.status == DecomposeStatus::not_finite)
    throw cli::InputError("node " + w.scene.hierarchy[w.selected].name + "'s world matrix is not finite; nothing to decompose");
  s.duration = lessons::lessonDuration(*s.lesson, w);
  if (o.at && (*o.at < 0 || *o.at > s.duration))
    throw UsageError("--at takes a lesson time from 0 to " + text::formatShown("%g", s.duration) + " for lesson " + std::string(s.lesson->id));
  return s;
}

/// A lesson's sequence, and how many entries at its end only widen the shared framing.
struct LessonSequence {
  Frames frames;
  std::size_t framingFrames = 0;
};

/// The lesson's frames: one at --at T, else --frames N spread over one pass (default 61, or one per
/// step of a discrete lesson; a still lesson: one frame). The views' framing, gathered over the
/// pass, is one extra entry that writeFrames drops after sharing the framing.
LessonSequence lessonFrames(LessonSource& s, const RenderRequest& o) {
  LessonSequence out;
  if (o.at) {
    out.frames.push_back(s.frameAt(static_cast<float>(*o.at)));
    return out;
  }
  const int steps = static_cast<int>(s.duration + 0.5f) + 1;
  const int count = s.duration > 0.0f ? o.frames.value_or(s.lesson->motion.discrete ? steps : kDefaultLessonFrames) : 1;
  std::vector<render::FrameDesc> framing;
  for (int i = 0; i < count; ++i) {
    lessons::LessonView view = s.viewAt(count == 1 ? 0.0f : s.duration * float(i) / float(count - 1));
    out.frames.push_back(std::move(view.panels));
    for (render::FrameDesc& f : view.framing) framing.push_back(std::move(f));
  }
  if (!framing.empty()) {
    out.frames.push_back(std::move(framing));
    out.framingFrames = 1;
  }
  return out;
}

// ---- Handouts: every source as one page per language.

// One framing for the whole handout, so the pictures of consecutive steps line up.
void shareHandoutFraming(HandoutPage& page) {
  Frames all;
  for (auto& step : page.steps) {
    all.push_back(step.picture);
    for (auto& f : step.animation) all.push_back(f);
  }
  shareFraming(all);
  std::size_t k = 0;
  for (auto& step : page.steps) {
    step.picture = all[k++];
    for (auto& f : step.animation) f = all[k++];
  }
}

/// A lesson with narration rows: step s pictures lesson time duration * s / n, its animation the
/// time before it (about --frames / n frames).
HandoutPage narratedHandout(LessonSource& s, const RenderRequest& o, const std::string& tag) {
  using text::TextId;
  const lessons::LessonNarration& n = *s.lesson->narration;
  HandoutPage page = catalogueHandoutPage(tag);
  const std::string& name = s.workspace.scene.hierarchy[s.workspace.selected].name;
  page.title = text::phrase(n.title, name);
  page.intro = text::phrase(n.intro, name, s.workspace.policy);
  const int count = static_cast<int>(n.steps.size());
  const int perStep = std::max(2, (o.frames.value_or(kDefaultLessonFrames) + count - 1) / count);
  for (int k = 1; k <= count; ++k) {
    const lessons::NarrationStep& row = n.steps[static_cast<std::size_t>(k - 1)];
    const float t0 = s.duration * float(k - 1) / float(count), t1 = s.duration * float(k) / float(count);
    HandoutStep step;
    step.title = text::tr(row.title);
    step.narration = text::tr(row.text);
    step.pictureAlt = text::phrase(n.pictureAlt, std::to_string(k), name, std::string(row.term));
    step.animationAlt = text::phrase(n.animationAlt, std::to_string(k), name, std::string(row.term));
    step.picture = s.frameAt(t1);
    for (int i = 0; i < perStep; ++i) step.animation.push_back(s.frameAt(t0 + (t1 - t0) * float(i) / float(perStep - 1)));
    page.steps.push_back(std::move(step));
  }
  return page;
}

std::string joinLines(const std::vector<render::FrameDesc>& panels) {
  std::string out;
  for (const render::FrameDesc& f : panels)
    for (const std::string& line : f.panelLines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

/// A source without narration rows: one step per entry of `keyframes` (its last frame the picture,
/// all of them its animation), or without keyframes one step whose animation is the whole
/// `sequence`. The words are the frames' own: a step's title is its caption, its narration its
/// panel lines.
HandoutPage framesHandout(const Frames& sequence, const std::vector<Frames>& keyframes, const std::string& title,
                          const std::string& intro, const std::string& tag) {
  using text::TextId;
  if (keyframes.empty() && !sequence.empty()) return framesHandout({}, {sequence}, title, intro, tag);
  HandoutPage page = catalogueHandoutPage(tag);
  page.title = title;
  page.intro = intro;
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const Frames& frames = keyframes[k];
    HandoutStep step;
    step.picture = frames.back();
    step.title = step.picture.empty() ? title : step.picture.front().caption;
    step.narration = joinLines(step.picture);
    step.pictureAlt = text::phrase(TextId::handout_frames_picture_alt, std::to_string(k + 1), step.title);
    step.animationAlt = text::phrase(TextId::handout_frames_animation_alt, std::to_string(k + 1), step.title);
    if (frames.size() > 1) step.animation = frames;
    page.steps.push_back(std::move(step));
  }
  return page;
}

// ---- Writing.

encode::EncodeOptions encodeOptions(const RenderRequest& o) {
  encode::EncodeOptions e;
  e.fps = o.fps.value_or(e.fps);
  e.loopCount = o.loop.value_or(e.loopCount);
  return e;
}

std::unique_ptr<HeadlessRenderer> makeRenderer(const RenderRequest& o) {
  HeadlessOptions options;
  options.quiet = o.quiet;
  HeadlessRendererResult created = HeadlessRenderer::create(options);
  if (!created.renderer) throw cli::InputError(created.error);
  return std::move(created.renderer);
}

// The catalogue language of a --lang tag (parsing accepts only tags the catalogue holds).
text::Language languageFor(const std::string& tag) { return text::parseLanguageName(tag).value_or(text::Language::en); }

int writeHandoutPages(const std::vector<HandoutPage>& pages, const RenderRequest& o) {
  HandoutOptions options;
  options.width = o.width;
  options.height = o.height;
  options.animation = encodeOptions(o);
  if (!o.fps) options.animation.fps = kHandoutFps;
  const HeadlessResult result = writeHandout(*makeRenderer(o), pages, *o.html, options);
  if (!result) throw cli::InputError(result.error);
  if (!o.quiet) std::cout << (std::filesystem::path(*o.html) / "index.html").string() << "\n";
  return cli::kExitOk;
}

// Frame i of a sequence played forward then back (ends not doubled): 0 1 2 3 2 1.
int pingpongIndex(int i, int count) { return i < count ? i : 2 * (count - 1) - i; }

int writeFrames(Frames frames, const RenderRequest& o, std::size_t framingFrames) {
  shareFraming(frames);
  frames.resize(frames.size() - framingFrames);
  const std::optional<encode::SequenceFormat> animated = animatedFormat(o);
  if (frames.size() > 1 && o.output && !animated)
    throw UsageError(std::to_string(frames.size()) + " frames: use --out DIR or --output FILE.gif / FILE.mp4 instead of --output FILE.png");
  if (o.pingpong && frames.size() < 2) throw UsageError("--pingpong needs a sequence (a --sweep or a lesson)");
  const int count = static_cast<int>(frames.size());
  const int played = o.pingpong ? 2 * count - 2 : count;
  const FrameSource source = [&](int i) { return frames[static_cast<std::size_t>(o.pingpong ? pingpongIndex(i, count) : i)]; };
  const std::unique_ptr<HeadlessRenderer> renderer = makeRenderer(o);
  HeadlessResult result;
  if (animated) result = renderer->renderAnimation(played, source, o.width, o.height, *o.output, encodeOptions(o));
  else if (o.output) result = renderer->renderToPng(frames.front(), o.width, o.height, *o.output);
  else result = renderer->renderSequence(played, source, o.width, o.height, *o.outDir);
  if (!result) throw cli::InputError(result.error);
  if (!o.quiet) {
    if (o.output) std::cout << *o.output << "\n";
    else std::cout << result.framesWritten << " frames in " << *o.outDir << "\n";
  }
  return cli::kExitOk;
}

/// A lesson's handout page in the catalogue's current language.
HandoutPage lessonHandout(LessonSource& s, const RenderRequest& o, const std::string& tag) {
  if (s.lesson->narration != nullptr) {
    HandoutPage page = narratedHandout(s, o, tag);
    shareHandoutFraming(page);
    return page;
  }
  // One step per integer lesson time (the polar lesson's iterates), its animation the time before.
  std::vector<Frames> keyframes;
  const int count = static_cast<int>(s.duration + 0.5f);
  for (int k = (count == 0 ? 0 : 1); k <= count; ++k) {
    Frames frames;
    if (k > 0) frames.push_back(s.frameAt(float(k - 1)));
    frames.push_back(s.frameAt(float(k)));
    keyframes.push_back(std::move(frames));
  }
  const std::string title = text::phrase(text::TextId::handout_frames_title, text::tr(s.lesson->title), s.workspace.scene.name,
                                         s.workspace.policy);
  HandoutPage page = framesHandout({}, keyframes, title, text::tr(s.lesson->help), tag);
  shareHandoutFraming(page);
  return page;
}

int renderLesson(Scene scene, const RenderRequest& o) {
  if (o.html) {
    std::vector<HandoutPage> pages;
    for (const std::string& tag : o.languages) {  // one page per language, each built in it
      text::setLanguage(languageFor(tag));
      LessonSource s = openLessonSource(scene, o);
      pages.push_back(lessonHandout(s, o, tag));
      pages.back().language = tag;
    }
    return writeHandoutPages(pages, o);
  }
  LessonSource s = openLessonSource(std::move(scene), o);
  LessonSequence sequence = lessonFrames(s, o);
  return writeFrames(std::move(sequence.frames), o, sequence.framingFrames);
}

int renderScene(const Scene& scene, const RenderRequest& o) {
  if (o.html) {
    std::vector<HandoutPage> pages;
    for (const std::string& tag : o.languages) {
      text::setLanguage(languageFor(tag));
      const Frames frames = sceneFrames(scene, o);
      const std::string mode = cli::effectiveMode(o.mode, scene);
      HandoutPage page = framesHandout(frames, {}, text::phrase(text::TextId::handout_frames_title, text::tr(text::TextId::lesson_scene_title),
                                                                scene.name, mode),
                                       text::tr(text::TextId::lesson_scene_help), tag);
      shareHandoutFraming(page);
      page.language = tag;
      pages.push_back(std::move(page));
    }
    return writeHandoutPages(pages, o);
  }
  return writeFrames(sceneFrames(scene, o), o, 0);
}

}  // namespace

int runRenderCommand(std::vector<std::string> args, std::span<const HostedLessonFrames> hosted) {
  RenderRequest o;
  if (!parse(std::move(args), o, hosted)) return cli::kExitOk;
  validateOutput(o);
  const HostedLessonFrames* host = hostedFor(o, hosted);
  if (host != nullptr) validateHosted(o, *host);
  else validateDrawn(o);
  resolveFrameLanguages(o.languages);
  text::setLanguage(languageFor(o.languages.front()));  // captions are built below
  if (host != nullptr) return host->run(o);

  Scene scene = cli::resolveScene(o.sceneSpec);
  for (const auto& s : o.sets) cli::applySet(scene, s);
  if (o.lesson) return renderLesson(std::move(scene), o);
  return renderScene(scene, o);
}

}  // namespace skewlab::headless
