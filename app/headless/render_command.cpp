#include "headless/render_command.hpp"

#include "encode/sequence_encoder.hpp"
#include "headless/frame_languages.hpp"
#include "headless/handout.hpp"
#include "headless/headless_renderer.hpp"
#include "render/camera.hpp"
#include "render/describe_scene.hpp"
#include "render/renderer.hpp"
#include "render/factor_chain_caption.hpp"
#include "render/imgui_layer.hpp"
#include "text/number_format.hpp"
#include "text/phrase.hpp"

#include <cli/args.hpp>
#include <cli/report.hpp>
#include <cli/scene_options.hpp>

#include <skewlab/decompose/affine.hpp>
#include <skewlab/factor_chain.hpp>
#include <skewlab/policy.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace skewlab::headless {
namespace {

using cli::UsageError;

// The comparison grid's limit: 2 rows of 3 (render/renderer.hpp's panelGrid).
constexpr std::size_t kMaxComparePanels = 6;

struct RenderOptions {
  std::string sceneSpec = "abc";
  std::optional<std::string> mode;  // unset: the scene file's "policy", else chain
  std::vector<std::string> compare;
  std::optional<std::string> ghost;
  std::vector<std::string> sets;
  std::optional<std::string> sweep;
  std::optional<std::string> lesson;
  std::string lessonNode = "B";
  int lessonFrames = 61;
  std::optional<double> lessonAt;
  int width = 1280;
  int height = 720;
  bool sizeGiven = false;
  std::optional<std::string> outDir;
  std::optional<std::string> output;
  std::optional<std::string> html;
  std::vector<std::string> languages;  // --lang tags (en, zh); empty: the locale's
  std::optional<int> fps;
  std::optional<int> loop;
  bool pingpong = false;
  bool quiet = false;
};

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
std::vector<render::FrameDesc> scenePanels(const Scene& scene, std::vector<PanelPolicy>& panels, const RenderOptions& o,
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

std::string vecText(const Vec3<float>& v) {
  return "(" + text::fixed(v.x, 3) + ", " + text::fixed(v.y, 3) + ", " + text::fixed(v.z, 3) + ")";
}

// The factor-chain lesson frame at `time`: the node's rectangle drawn with core's chain matrix.
render::FrameDesc lessonPanel(const Scene& scene, NodeIndex node, const AffineDecomposition<float>& d,
                              const std::string& policyName, float time) {
  const FactorChainFrame<float> f = factorChainAt(d, time);
  Hierarchy single;
  NodeT<float> copy = scene.hierarchy[node];
  copy.parent = kNoParent;
  single.add(copy);
  const WorldMatrices<float> now{{f.matrix}}, before{{f.previousStage}};
  render::SceneDescription description;
  description.sceneName = scene.name;
  description.policyName = policyName;
  description.parameterText = render::factorChainCaption(copy.name, f.step);
  description.ghostWorld = &before;
  description.ghostPolicyName = text::tr(text::TextId::render_factor_chain_previous);
  render::FrameDesc frame = render::describeScene(single, now, description);
  frame.panelLines.insert(frame.panelLines.begin(), render::factorChainLine(f.step));
  frame.panelLines.push_back(text::phrase(text::TextId::render_factor_chain_factors, vecText(d.k), d.f < 0 ? "-1" : "+1",
                                          vecText(d.t), text::fixed(f.fraction * 100.0, 0)));
  return frame;
}

// Frame i of a sequence played forward then back (ends not doubled): 0 1 2 3 2 1.
int pingpongIndex(int i, int count) { return i < count ? i : 2 * (count - 1) - i; }

// The factor-chain lesson as handout steps: step s animates lesson time s-1 -> s over about
// `frames` / 5 frames; its picture is the chain at time s. Words from the catalogue ("Handout").
HandoutPage factorChainHandout(const Scene& scene, NodeIndex node, const AffineDecomposition<float>& d,
                               const RenderOptions& o) {
  using text::TextId;
  static constexpr std::array<std::array<TextId, 2>, kFactorChainSteps> kSteps{{
      {TextId::handout_factor_chain_step1_title, TextId::handout_factor_chain_step1_text},
      {TextId::handout_factor_chain_step2_title, TextId::handout_factor_chain_step2_text},
      {TextId::handout_factor_chain_step3_title, TextId::handout_factor_chain_step3_text},
      {TextId::handout_factor_chain_step4_title, TextId::handout_factor_chain_step4_text},
      {TextId::handout_factor_chain_step5_title, TextId::handout_factor_chain_step5_text},
  }};
  HandoutPage page = catalogueHandoutPage(std::string(text::languageName(text::currentLanguage())));
  const std::string& name = scene.hierarchy[node].name;
  const std::string mode = cli::effectiveMode(o.mode, scene);
  page.title = text::phrase(TextId::handout_factor_chain_title, name);
  page.intro = text::phrase(TextId::handout_factor_chain_intro, name, mode);
  const int perStep = std::max(2, (o.lessonFrames + kFactorChainSteps - 1) / kFactorChainSteps);
  std::vector<std::vector<render::FrameDesc>> all;
  for (int s = 1; s <= kFactorChainSteps; ++s) {
    HandoutStep step;
    const std::string n = std::to_string(s), formula(kFactorChainFormulas[static_cast<std::size_t>(s)]);
    step.title = text::tr(kSteps[static_cast<std::size_t>(s - 1)][0]);
    step.narration = text::tr(kSteps[static_cast<std::size_t>(s - 1)][1]);
    step.pictureAlt = text::phrase(TextId::handout_picture_alt, n, name, formula);
    step.animationAlt = text::phrase(TextId::handout_animation_alt, n, name, formula);
    step.picture = {lessonPanel(scene, node, d, mode, float(s))};
    for (int i = 0; i < perStep; ++i)
      step.animation.push_back({lessonPanel(scene, node, d, mode, float(s - 1) + float(i) / float(perStep - 1))});
    page.steps.push_back(std::move(step));
  }
  // One framing for the whole handout, so the pictures of consecutive steps line up.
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
  return page;
}

}  // namespace

namespace {
std::string fpsText(encode::FpsRange r) { return std::to_string(r.min) + "-" + std::to_string(r.max); }
}  // namespace

std::string renderHelp() {
  return "usage: skewlab render [--scene abc|PATH] [--mode POLICY] [--compare P1,P2,...] [--ghost POLICY]\n"
         "                      [--set NODE.FIELD=VALUE ...] [--sweep NODE.FIELD.C=FROM:TO:STEPS]\n"
         "                      [--lesson factor-chain [--node NAME] [--frames N | --at T]]\n"
         "                      [--size WxH] (--output FILE.png|.gif|.mp4 | --out DIR | --html DIR)\n"
         "                      [--fps N] [--loop N] [--pingpong] [--lang en|zh|LIST] [--quiet]\n"
         "       skewlab render --story [--step N] [--lang en|zh|LIST] [--size WxH] [--fps N] [--frames N]\n"
         "                      (--out DIR | --output FILE.png|.gif|.mp4 | --html DIR)\n"
         "\n"
         "Renders lesson frames headlessly (OSMesa, no display needed) to PNG, GIF or MP4 (or a lesson handout\n"
         "page): the world grid, each node's rectangle, its basis arrows and the x/y angle core computed,\n"
         "a caption and the matrices.\n"
         "\n"
         "  --mode P       inheritance policy (default: the scene file's \"policy\", else chain): " + cli::policyNamesJoined(", ") + "\n"
         "  --compare LIST up to 6 policies in one frame, each panel captioned (e.g. chain,trs): up to 3 side by\n"
         "                 side, more in a 2x3 grid captioned with each policy's engine, setting and B's\n"
         "                 x/y angle (default size 1920x1080 then)\n"
         "  --ghost P      draw each node under policy P as a dashed ghost (e.g. --mode chain --ghost trs)\n"
         "  --set, --sweep as in `skewlab world`; a sweep writes one frame per step, in order\n"
         "  --lesson factor-chain  the node's linear part built up I -> Uᵀ -> K·Uᵀ -> S -> Q·S = X -> T·X,\n"
         "                 each factor grown from the identity; --node (default B) picks the node, --frames N\n"
         "                 (default 61) the sequence length, --at T (0.." + std::to_string(kFactorChainSteps) + ") one frame at lesson time T\n"
         "  --story        the story lesson's steps as handouts, one 1920x1080 presenter frame per step\n"
         "                 (DIR/story_01.png ...); see `skewlab app --help` for the steps. --output F.gif|.mp4:\n"
         "                 the whole lesson, --frames N per step (default 3 s), or with --step N one loop of\n"
         "                 that step's motion; --html DIR: the story's handout page (GIF, MP4, HTML: 960x540)\n"
         "  --size WxH     pixels (default 1280x720); sizes scale, so 3840x2160 is a sharper 1280x720\n"
         "  --output F     F.png: one frame; F.gif or F.mp4: the whole sequence (any sweep, lesson, compare)\n"
         "                 as one animation, encoded while the frames render. GIF: one palette, no dithering,\n"
         "                 loops forever; MP4: H.264 yuv420p (+faststart, odd sizes padded by one pixel)\n"
         "  --out DIR      frames as DIR/frame_0000.png ...\n"
         "  --fps N        frames per second of a GIF (" + fpsText(encode::kGifFps) + ") or MP4 (" + fpsText(encode::kMp4Fps) +
         "), default " + std::to_string(encode::EncodeOptions{}.fps) + "\n"
         "  --loop N       a GIF plays N times (default 0: forever)\n"
         "  --pingpong     the sequence plays forward, then back (for sweeps that should swing back)\n"
         "  --html DIR     with --lesson factor-chain: DIR/index.html, a handout page of the lesson's steps,\n"
         "                 each with its narration, a picture (PNG) and an animation (GIF); --size default 640x360,\n"
         "                 --fps default 12, --frames (default 61) shared among the 5 steps\n"
         "  --lang en|zh   captions in English or Simplified Chinese (default: the locale, LC_ALL /\n"
         "                 LC_MESSAGES / LANG starting with zh -> Chinese; needs fonts-wqy-microhei);\n"
         "                 with --html a list (en,zh): one handout page per language\n"
         "  --quiet        no progress bar\n"
         "\n"
         "Files are written to a temp name and renamed, so no truncated file is ever left under the final name.\n";
}

namespace {

encode::EncodeOptions encodeOptions(const RenderOptions& o) {
  encode::EncodeOptions e;
  e.fps = o.fps.value_or(e.fps);
  e.loopCount = o.loop.value_or(e.loopCount);
  return e;
}

std::unique_ptr<HeadlessRenderer> makeRenderer(const RenderOptions& o) {
  HeadlessOptions options;
  options.quiet = o.quiet;
  HeadlessRendererResult created = HeadlessRenderer::create(options);
  if (!created.renderer) throw cli::InputError(created.error);
  return std::move(created.renderer);
}

// The catalogue language of a --lang tag (parsing accepts only tags the catalogue holds).
text::Language languageFor(const std::string& tag) { return text::parseLanguageName(tag).value_or(text::Language::en); }

int writeLessonHandout(const std::vector<HandoutPage>& pages, const RenderOptions& o) {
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

}  // namespace

int runRenderCommand(std::vector<std::string> args) {
  RenderOptions o;
  cli::ArgCursor cursor(std::move(args));
  while (!cursor.done()) {
    if (cursor.flag("-h") || cursor.flag("--help")) {
      std::cout << renderHelp();
      return cli::kExitOk;
    }
    if (auto v = cursor.option("--scene")) o.sceneSpec = *v;
    else if (auto m = cursor.option("--mode")) o.mode = cli::checkPolicy(*m);
    else if (auto c = cursor.option("--compare")) {
      o.compare.clear();
      for (auto name : cli::split(*c, ',')) o.compare.push_back(cli::checkPolicy(cli::trim(name)));
      if (o.compare.size() > kMaxComparePanels)
        throw UsageError("--compare takes at most " + std::to_string(kMaxComparePanels) + " policies, got " +
                         std::to_string(o.compare.size()));
    } else if (auto g = cursor.option("--ghost")) o.ghost = cli::checkPolicy(*g);
    else if (auto s = cursor.option("--set")) o.sets.push_back(*s);
    else if (auto w = cursor.option("--sweep")) o.sweep = *w;
    else if (auto l = cursor.option("--lesson")) {
      if (*l != "factor-chain") throw UsageError("unknown lesson \"" + *l + "\" (expected factor-chain)");
      o.lesson = *l;
    } else if (auto n = cursor.option("--node")) o.lessonNode = *n;
    else if (auto f = cursor.option("--frames")) o.lessonFrames = static_cast<int>(cli::parseInteger(*f, "--frames", 1, 100000));
    else if (auto t = cursor.option("--at")) {
      o.lessonAt = cli::parseNumber(*t, "--at");
      if (*o.lessonAt < 0 || *o.lessonAt > kFactorChainSteps) throw UsageError("--at takes a lesson time from 0 to " + std::to_string(kFactorChainSteps));
    } else if (auto z = cursor.option("--size")) {
      const cli::ImageSize size = cli::parseImageSize(*z, "--size");
      o.width = size.width;
      o.height = size.height;
      o.sizeGiven = true;
    } else if (auto d = cursor.option("--out")) o.outDir = *d;
    else if (auto p = cursor.option("--output")) o.output = *p;
    else if (auto h = cursor.option("--html")) o.html = *h;
    else if (auto lang = cursor.option("--lang")) {
      if (std::string error = parseLanguageTags(*lang, o.languages); !error.empty()) throw UsageError(error);
    } else if (auto fps = cursor.option("--fps")) o.fps = static_cast<int>(cli::parseInteger(*fps, "--fps", encode::kAnyFps.min, encode::kAnyFps.max));
    else if (auto loop = cursor.option("--loop")) o.loop = static_cast<int>(cli::parseInteger(*loop, "--loop", 0, 65535));
    else if (cursor.flag("--pingpong")) o.pingpong = true;
    else if (cursor.flag("--quiet")) o.quiet = true;
    else throw UsageError("unknown argument \"" + cursor.peek() + "\"");
  }
  if ((o.output ? 1 : 0) + (o.outDir ? 1 : 0) + (o.html ? 1 : 0) > 1)
    throw UsageError("give one of --output FILE, --out DIR or --html DIR");
  if (!o.output && !o.outDir && !o.html)
    throw UsageError("say where to write: --output FILE.png|.gif|.mp4, --out DIR or --html DIR");
  std::optional<encode::SequenceFormat> animated;
  if (o.output) {
    animated = encode::formatForPath(*o.output);
    std::string ext = std::filesystem::path(*o.output).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!animated && ext != ".png")
      throw UsageError("--output \"" + *o.output + "\": expected a .png, .gif or .mp4 file name");
  }
  if (o.html && !o.lesson) throw UsageError("--html writes a lesson's handout: add --lesson factor-chain");
  if (o.html && o.lessonAt) throw UsageError("--html and --at cannot be combined (the handout shows every step)");
  if ((o.fps || o.loop) && !animated && !o.html) throw UsageError("--fps and --loop belong to --output FILE.gif or FILE.mp4 (or --html)");
  if (o.loop && animated == encode::SequenceFormat::mp4) throw UsageError("--loop: an MP4 has no loop count (players loop it)");
  if (o.fps && (animated || o.html))  // a handout's animations are GIFs
    if (std::string why = encode::fpsProblem(animated.value_or(encode::SequenceFormat::gif), *o.fps); !why.empty()) throw UsageError(why);
  if (o.pingpong && o.html) throw UsageError("--pingpong and --html cannot be combined");
  if (o.lesson && o.sweep) throw UsageError("--lesson and --sweep cannot be combined");
  if (o.lesson && !o.compare.empty()) throw UsageError("--lesson and --compare cannot be combined");
  if (!o.lesson && (o.lessonAt || o.lessonNode != "B")) throw UsageError("--at and --node belong to --lesson factor-chain");

  if (o.html && !o.sizeGiven) o.width = 640, o.height = 360;
  if (o.languages.size() > 1 && !o.html) throw UsageError("--lang takes one language for frames (a list only with --html)");
  resolveFrameLanguages(o.languages);
  text::setLanguage(languageFor(o.languages.front()));  // captions are built below

  if (!o.sizeGiven && o.compare.size() > static_cast<std::size_t>(render::kPanelsInOneRow)) {
    o.width = 1920;
    o.height = 1080;
  }
  Scene scene = cli::resolveScene(o.sceneSpec);
  for (const auto& s : o.sets) cli::applySet(scene, s);
  const std::string mode = cli::effectiveMode(o.mode, scene);
  std::optional<cli::SweepSpec> sweep;
  if (o.sweep) sweep = cli::parseSweep(*o.sweep, scene);

  std::vector<std::vector<render::FrameDesc>> frames;
  if (o.lesson) {
    const auto node = scene.hierarchy.find(o.lessonNode);
    if (!node) throw UsageError("--node: no node \"" + o.lessonNode + "\" in scene " + scene.name);
    const WorldMatrices<float> world = cli::makeScenePolicy(scene, mode)->evaluate(scene.hierarchy);
    const AffineDecomposition<float> d = affineDecompose(world.world[*node]);
    if (d.status == DecomposeStatus::not_finite)
      throw cli::InputError("node " + o.lessonNode + "'s world matrix is not finite; nothing to decompose");
    if (o.html) {
      // One page per language, each built with the catalogue switched to it.
      std::vector<HandoutPage> pages;
      for (const std::string& tag : o.languages) {
        text::setLanguage(languageFor(tag));
        pages.push_back(factorChainHandout(scene, *node, d, o));
        pages.back().language = tag;
      }
      return writeLessonHandout(pages, o);
    }
    if (o.lessonAt) {
      frames.push_back({lessonPanel(scene, *node, d, mode, static_cast<float>(*o.lessonAt))});
    } else {
      for (int i = 0; i < o.lessonFrames; ++i) {
        const float time = o.lessonFrames == 1 ? 0.0f : float(kFactorChainSteps) * float(i) / float(o.lessonFrames - 1);
        frames.push_back({lessonPanel(scene, *node, d, mode, time)});
      }
    }
  } else {
    std::vector<PanelPolicy> panels;
    for (const auto& name : o.compare.empty() ? std::vector<std::string>{mode} : o.compare)
      panels.push_back({name, cli::makeScenePolicy(scene, name), o.ghost ? cli::makeScenePolicy(scene, *o.ghost) : nullptr});
    const int steps = sweep ? sweep->steps : 1;
    for (int step = 0; step < steps; ++step) {
      std::string parameter;
      if (sweep) {
        cli::setParameter(scene, sweep->parameter, {sweep->valueAt(step)});
        parameter = parameterCaption(*sweep, sweep->valueAt(step));
      }
      frames.push_back(scenePanels(scene, panels, o, parameter));
    }
  }
  if (frames.size() > 1) shareFraming(frames);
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

}  // namespace skewlab::headless
