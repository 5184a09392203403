// story: the table of the story lesson's steps and its motions (see story.hpp), and what the steps
// do to the workspace. Each row's setup is a function (it builds a scene state); each narration is
// a catalogue row whose numbers a function reads from core's results; each motion is a StoryMotion.
// It does NOT draw, and it does NOT compute geometry: angles are diagnoseBasis's, factors
// affineDecompose's, world matrices the policies' (all through evaluate()).
#include "lessons/story.hpp"

#include "lessons/factor_chain.hpp"
#include "lessons/lesson.hpp"
#include "lessons/polar.hpp"
#include "lessons/snuggle.hpp"
#include "text/number_format.hpp"

#include <skewlab/decompose/snuggle.hpp>
#include <skewlab/diagnostics.hpp>
#include <skewlab/transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace skewlab::lessons {

namespace {

using text::TextId;
using text::trf;

StoryState& story(Workspace& w) { return stateOf<StoryState>(w); }
const StoryState& story(const Workspace& w) { return stateOf<StoryState>(w); }

float rotationZDeg(const Workspace& w, NodeIndex i) { return degrees(eulerXYZFromQuat(w.scene.hierarchy[i].local.rotation).z); }
void setRotationZ(Workspace& w, float deg) {
  const NodeIndex b = storyMovingNode(w);
  if (b != kNoParent) w.scene.hierarchy[b].local.rotation = quatFromEulerXYZ(Vec3<float>(0, 0, radians(deg)));
}

// ---- Motions: each a small struct (story.hpp). The numbers are the motions' own.

std::pair<float, float> noRange(const Workspace&) { return {0.0f, 0.0f}; }
float zero(const Workspace&) { return 0.0f; }
void noPose(Workspace&, float) {}
float noClock(const Workspace&, float) { return 0.0f; }
const StoryMotion kStill{"none", StorySlider::none, TextId::story_rotation_slider, zero, noRange, zero, noPose, noClock};

// B's rotation z turns round and round, from the text's 38°.
constexpr float kSpinDegPerSecond = 30.0f;
constexpr float kSpinStartDeg = 38.0f;  // the text's B: rotation (0, 0, 38)
const StoryMotion kSpin{
    "spin", StorySlider::rotation, TextId::story_rotation_slider,
    [](const Workspace&) { return 360.0f / kSpinDegPerSecond; },
    [](const Workspace&) { return std::pair<float, float>{0.0f, 360.0f}; },
    [](const Workspace& w) {
      const NodeIndex b = storyMovingNode(w);
      const float z = b == kNoParent ? 0.0f : rotationZDeg(w, b);
      return z < 0.0f ? z + 360.0f : z;
    },
    [](Workspace& w, float t) { setRotationZ(w, std::fmod(kSpinStartDeg + kSpinDegPerSecond * t, 360.0f)); },
    [](const Workspace&, float value) {
      const float clock = (value - kSpinStartDeg) / kSpinDegPerSecond;
      return clock < 0.0f ? clock + 360.0f / kSpinDegPerSecond : clock;  // a full turn later
    }};

// B's rotation z goes 0° -> 90° -> 0° (the snuggle swap at 45° and back).
constexpr float kSweepDegPerSecond = 15.0f;
constexpr float kSweepTopDeg = 90.0f;
const StoryMotion kSweep{
    "sweep", StorySlider::rotation, TextId::story_rotation_slider,
    [](const Workspace&) { return 2.0f * kSweepTopDeg / kSweepDegPerSecond; },
    [](const Workspace&) { return std::pair<float, float>{0.0f, kSweepTopDeg}; },
    [](const Workspace& w) {
      const NodeIndex b = storyMovingNode(w);
      return b == kNoParent ? 0.0f : rotationZDeg(w, b);
    },
    [](Workspace& w, float t) {
      const float period = 2.0f * kSweepTopDeg / kSweepDegPerSecond;
      const float phase = std::fmod(t, period) * kSweepDegPerSecond;
      setRotationZ(w, phase <= kSweepTopDeg ? phase : 2.0f * kSweepTopDeg - phase);
    },
    [](const Workspace&, float value) { return std::clamp(value, 0.0f, kSweepTopDeg) / kSweepDegPerSecond; }};

// The factor-chain lesson plays I -> Uᵀ -> ... -> T·X at its tab's default speed, holds the
// finished matrix for one step's time, and starts over (as the tab's Play does).
constexpr float kChainStepsPerSecond = 0.5f;
const StoryMotion kChain{
    "factor-chain", StorySlider::time, TextId::story_chain_slider,
    [](const Workspace&) { return (static_cast<float>(kFactorChainSteps) + 1.0f) / kChainStepsPerSecond; },
    [](const Workspace&) { return std::pair<float, float>{0.0f, static_cast<float>(kFactorChainSteps)}; },
    [](const Workspace& w) { return stateOf<FactorChainState>(w).t; },
    [](Workspace& w, float t) {
      FactorChainState& c = stateOf<FactorChainState>(w);
      c.playing = false;
      c.t = std::fmod(t * kChainStepsPerSecond, static_cast<float>(kFactorChainSteps) + 1.0f);
    },
    [](const Workspace&, float value) { return value / kChainStepsPerSecond; }};

// The polar lesson's iterate steps Q_0, Q_1, ... and starts over; its loop is core's iterate count.
constexpr float kPolarSecondsPerIterate = 0.8f;
int iterates(const Workspace& w) { return std::max(1, polarIterateCount(stateOf<PolarState>(w))); }
const StoryMotion kPolarIterates{
    "polar-iterates", StorySlider::iterate, TextId::story_polar_slider,
    [](const Workspace& w) { return static_cast<float>(iterates(w)) * kPolarSecondsPerIterate; },
    [](const Workspace& w) { return std::pair<float, float>{0.0f, static_cast<float>(std::max(0, polarIterateCount(stateOf<PolarState>(w)) - 1))}; },
    [](const Workspace& w) { return static_cast<float>(stateOf<PolarState>(w).step); },
    [](Workspace& w, float t) { stateOf<PolarState>(w).step = static_cast<int>(std::floor(t / kPolarSecondsPerIterate)) % iterates(w); },
    [](const Workspace&, float value) { return (std::round(value) + 0.5f) * kPolarSecondsPerIterate; }};

const std::array<const StoryMotion*, 5> kMotions{&kStill, &kSpin, &kSweep, &kChain, &kPolarIterates};

// ---- Setups: a preset, the two policies and how the second shows, the selected node.

struct Look {
  std::string_view preset, policy, compare;
  bool split, ghost;
  std::string_view select;
};

void load(Workspace& w, const Look& look) {
  if (auto scene = makePreset(look.preset)) replaceScene(w, std::move(*scene), {});
  w.policy = std::string(look.policy);
  w.comparePolicy = std::string(look.compare);
  w.splitView = look.split;
  w.ghostOverlay = look.ghost;
  if (auto found = w.scene.hierarchy.find(look.select)) w.selected = *found;
  stateOf<SnuggleState>(w).previousFrameReference = false;
}

void setupChain(Workspace& w) {
  load(w, {"abc", "chain", "chain", false, false, "B"});
  if (auto a = w.scene.hierarchy.find("A")) w.scene.hierarchy[*a].local.scale = Vec3<float>(1.0f);  // uniform first
}
void setupSkew(Workspace& w) { load(w, {"abc", "chain", "chain", false, false, "B"}); }
void setupDeep(Workspace& w) {
  load(w, {"deep", "chain", "chain", false, false, "N7"});
  w.selected = w.scene.hierarchy.size() - 1;
}
void setupTrs(Workspace& w) { load(w, {"abc", "chain", "trs", true, false, "B"}); }
void setupDecompose(Workspace& w) { load(w, {"abc", "chain", "chain", false, false, "B"}); }
void setupSweep(Workspace& w) { load(w, {"abc", "decompose", "decompose-temporal", true, false, "B"}); }
void setupMirror(Workspace& w) {
  load(w, {"abc", "decompose", "chain", false, true, "B"});
  if (auto a = w.scene.hierarchy.find("A")) w.scene.hierarchy[*a].local.scale.x = -2.0f;  // mirrored and non-uniform
}

// ---- Narrations: core's numbers, formatted, into the step's catalogue row.

std::string deg(double v) { return text::fixed(v, 1); }
std::string num(double v) { return text::fixed(v, 3); }
std::string scaleText(double v) { return text::formatShown("%g", v); }  // a scene's input: 2, -1, 1.25

const Mat4<float>& worldOf(const Workspace& w, NodeIndex i) { return w.world.world[static_cast<std::size_t>(i)]; }
float angleOf(const WorldMatrices<float>& m, NodeIndex i) { return diagnoseBasis(m.world[static_cast<std::size_t>(i)]).angleXYDeg; }
Vec3<float> parentScale(const Workspace& w) {
  const NodeIndex parent = w.scene.hierarchy[w.selected].parent;
  return parent == kNoParent ? Vec3<float>(1.0f) : w.scene.hierarchy[parent].local.scale;
}

std::string narrateChain(const Workspace& w) { return trf(TextId::story_1_text, deg(angleOf(w.world, w.selected)).c_str()); }

std::string narrateSkew(const Workspace& w) {
  const Vec3<float> scale = parentScale(w);
  return trf(TextId::story_2_text, scaleText(scale.x).c_str(), scaleText(scale.y).c_str(), scaleText(scale.z).c_str(),
             deg(rotationZDeg(w, w.selected)).c_str(), deg(angleOf(w.world, w.selected)).c_str());
}

std::string narrateDeep(const Workspace& w) {
  const NodeIndex last = w.scene.hierarchy.size() - 1;
  return trf(TextId::story_3_text, static_cast<int>(w.scene.hierarchy.size()), deg(angleOf(w.world, std::min<NodeIndex>(1, last))).c_str(),
             deg(angleOf(w.world, last)).c_str());
}

std::string narrateTrs(const Workspace& w) {
  return trf(TextId::story_4_text, deg(angleOf(w.world, w.selected)).c_str(), deg(angleOf(w.compareWorld, w.selected)).c_str());
}

std::string narrateDecompose(const Workspace& w) {
  const AffineDecomposition<float>& d = w.selection.decomposition;
  return trf(TextId::story_5_text, num(d.k.x).c_str(), num(d.k.y).c_str(), num(d.k.z).c_str(), text::formatShown("%+.0f", d.f).c_str());
}

std::string narratePolar(const Workspace& w) {
  const PolarState& p = stateOf<PolarState>(w);
  return trf(TextId::story_6_text, p.plain.iterations, p.scaled.iterations);
}

std::string narrateSnuggle(const Workspace& w) {
  const AffineDecomposition<float>& d = stateOf<SnuggleState>(w).snuggled;
  return trf(TextId::story_7_text, static_cast<int>(kSnuggleCandidates.size()), d.snuggleIndex, deg(degrees(d.snuggleAngleRad)).c_str());
}

std::string narrateSweep(const Workspace& w) {
  const auto length = [&](const WorldMatrices<float>& m) { return diagnoseBasis(m.world[static_cast<std::size_t>(w.selected)]).axisLengths.x; };
  return trf(TextId::story_8_text, deg(rotationZDeg(w, w.selected)).c_str(), num(length(w.world)).c_str(),
             num(length(w.compareWorld)).c_str());
}

std::string narrateMirror(const Workspace& w) {
  const Vec3<float> scale = parentScale(w);
  return trf(TextId::story_9_text, scaleText(scale.x).c_str(), scaleText(scale.y).c_str(), scaleText(scale.z).c_str(),
             num(diagnoseBasis(worldOf(w, w.selected)).det).c_str(), text::formatShown("%+.0f", w.selection.decomposition.f).c_str());
}

// The table: the source text's order. handoutSeconds puts each animation where a printed frame
// says the most (the sweep at 60°, past the swap; the factor chain half-way through S).
const std::array<StoryStep, 9> kSteps = {{
    {"chain", TextId::story_1_title, TextId::story_1_text, "scene", &kSpin, 0.0f, setupChain, narrateChain},
    {"skew", TextId::story_2_title, TextId::story_2_text, "scene", &kStill, 0.0f, setupSkew, narrateSkew},
    {"deep", TextId::story_3_title, TextId::story_3_text, "scene", &kStill, 0.0f, setupDeep, narrateDeep},
    {"trs", TextId::story_4_title, TextId::story_4_text, "scene", &kSpin, 0.0f, setupTrs, narrateTrs},
    {"decompose", TextId::story_5_title, TextId::story_5_text, "factor-chain", &kChain, 5.0f, setupDecompose, narrateDecompose},
    {"polar", TextId::story_6_title, TextId::story_6_text, "polar", &kPolarIterates, 0.9f, setupDecompose, narratePolar},
    {"snuggle", TextId::story_7_title, TextId::story_7_text, "snuggle", &kStill, 0.0f, setupDecompose, narrateSnuggle},
    {"swap", TextId::story_8_title, TextId::story_8_text, "scene", &kSweep, 4.0f, setupSweep, narrateSweep},
    {"mirror", TextId::story_9_title, TextId::story_9_text, "scene", &kStill, 0.0f, setupMirror, narrateMirror},
}};

int clampedStep(int index) { return std::clamp(index, 0, static_cast<int>(kSteps.size()) - 1); }

}  // namespace

std::span<const StoryStep> storySteps() { return kSteps; }
std::span<const StoryMotion* const> storyMotions() { return kMotions; }

const StoryStep& currentStoryStep(const Workspace& w) { return kSteps[static_cast<std::size_t>(clampedStep(story(w).step))]; }

void applyStoryStep(Workspace& w, int index) {
  StoryState& s = story(w);
  s.step = clampedStep(index);
  const StoryStep& step = currentStoryStep(w);
  if (!s.saved)
    s.saved = StoryState::SavedDocument{w.scene,    w.originalScene, w.scenePath,     w.dirty,     w.selected,
                                        w.policy,   w.comparePolicy, w.splitView,     w.ghostOverlay};
  stateOf<FactorChainState>(w).sceneReplaced();  // each step starts its lessons from the start
  stateOf<PolarState>(w).sceneReplaced();
  step.setup(w);
  s.appliedStep = s.step;
  s.clock = 0.0f;
  s.paused = false;
  evaluate(w);  // the polar motion needs the iterate count
  step.motion->pose(w, s.clock);
  evaluate(w);
}

void leaveStoryIfClosed(Workspace& w) {
  StoryState& s = story(w);
  if (!s.saved || w.lesson == StoryState::kLessonId || s.presenting) return;
  StoryState::SavedDocument d = std::move(*s.saved);
  s.saved.reset();
  s.appliedStep = -1;  // coming back sets the step up again
  replaceScene(w, std::move(d.scene), std::move(d.path));
  w.originalScene = std::move(d.originalScene);
  w.dirty = d.dirty;
  w.selected = d.selected;
  w.policy = std::move(d.policy);
  w.comparePolicy = std::move(d.comparePolicy);
  w.splitView = d.splitView;
  w.ghostOverlay = d.ghostOverlay;
  evaluate(w);
}

void returnFromStoryIfUnsaved(Workspace& w) {
  StoryState& s = story(w);
  if (!s.saved || !s.saved->dirty) return;
  s.presenting = false;
  openLesson(w, allLessons().front()->id);
  leaveStoryIfClosed(w);
}

void ensureStoryStep(Workspace& w) {
  if (story(w).appliedStep != story(w).step) applyStoryStep(w, story(w).step);
}

void goToStoryStep(Workspace& w, int direction) {
  story(w).step = clampedStep(story(w).step + direction);
  ensureStoryStep(w);
}

void advanceStory(Workspace& w, float dtSeconds) {
  StoryState& s = story(w);
  const StoryMotion& motion = *currentStoryStep(w).motion;
  if (s.paused || motion.seconds(w) <= 0.0f || s.appliedStep != s.step) return;
  s.clock += dtSeconds;
  motion.pose(w, s.clock);
}

float storyMotionSeconds(const Workspace& w) { return currentStoryStep(w).motion->seconds(w); }

std::string storyNarration(const Workspace& w) {
  if (!w.selection.valid || w.selected < 0 || static_cast<std::size_t>(w.selected) >= w.world.world.size()) return {};
  return currentStoryStep(w).narrate(w);
}

std::string storyTitle(int index) {
  return trf(TextId::story_step_title_format, clampedStep(index) + 1, text::tr(kSteps[static_cast<std::size_t>(clampedStep(index))].title));
}

NodeIndex storyMovingNode(const Workspace& w) {
  const auto found = w.scene.hierarchy.find("B");
  return found ? *found : kNoParent;
}

float storyMotionValue(const Workspace& w) { return currentStoryStep(w).motion->value(w); }

std::pair<float, float> storyMotionRange(const Workspace& w) { return currentStoryStep(w).motion->range(w); }

void setStoryMotionValue(Workspace& w, float value) {
  const StoryMotion& motion = *currentStoryStep(w).motion;
  if (motion.seconds(w) <= 0.0f) return;
  story(w).clock = motion.clockFor(w, value);
  motion.pose(w, story(w).clock);
}

void presentStoryStepAt(Workspace& w, int index, float seconds) {
  StoryState& s = story(w);
  s.step = index;
  openLesson(w, StoryState::kLessonId);
  s.presenting = true;
  ensureStoryStep(w);
  constexpr float kDt = 1.0f / 30.0f;
  for (float t = 0.0f; t + 0.5f * kDt < seconds; t += kDt) {
    advanceStory(w, std::min(kDt, seconds - t));
    evaluate(w);
  }
}

namespace {

void pauseStory(Workspace& w) { story(w).paused = !story(w).paused; }

void advanceStoryLesson(Workspace& w, float dtSeconds) {
  leaveStoryIfClosed(w);
  if (w.lesson != StoryState::kLessonId && !story(w).presenting) return;
  ensureStoryStep(w);
  advanceStory(w, dtSeconds);
}

/// The view of the lesson the step names (the plain scene view for "scene").
LessonView storyView(const Workspace& w) {
  const LessonModel* shown = findLesson(currentStoryStep(w).viewLesson);
  if (shown == nullptr || shown->describeView == nullptr || shown->id == StoryState::kLessonId) return describeSceneView(w);
  return shown->describeView(w);
}

std::unique_ptr<LessonState> makeStoryState() { return std::make_unique<StoryState>(); }

}  // namespace

// Its headless frames are presenter mode's, drawn by the app's host (app/gui/story_frames.cpp).
extern const LessonModel kStoryLesson;
const LessonModel kStoryLesson{"story",   TextId::lesson_story_title, TextId::lesson_story_help, makeStoryState, nullptr,
                               storyView, goToStoryStep,              pauseStory,                advanceStoryLesson, {}, nullptr};

}  // namespace skewlab::lessons
