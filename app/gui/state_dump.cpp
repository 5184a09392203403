// state_dump: the app's state after the last frame as JSON, for tests and scripted checks.
// Every number is core's: the scene as core serialises it, world matrices from the policy.
// It does NOT evaluate anything itself (the caller's state holds this frame's results).
#include "gui/app_host.hpp"
#include "gui/lessons/lesson.hpp"
#include "lessons/factor_chain.hpp"
#include "lessons/polar.hpp"
#include "lessons/snuggle.hpp"
#include "lessons/story.hpp"

#include <skewlab/io/atomic_write.hpp>
#include <skewlab/io/scene_file.hpp>

#include <nlohmann/json.hpp>

namespace skewlab::gui {

std::string writeStateDump(const AppState& state, const std::filesystem::path& path) {
  nlohmann::ordered_json j;
  j["format"] = "skewlab-app-state";
  j["scene"] = nlohmann::ordered_json::parse(serializeScene(state.scene));
  j["policy"] = state.policy;
  j["comparePolicy"] = state.comparePolicy;
  j["splitView"] = state.splitView;
  j["compareAll"] = state.compareAll;
  j["lesson"] = std::string(currentLesson(state).id);
  const Hierarchy& h = state.scene.hierarchy;
  j["selected"] = state.selected >= 0 && state.selected < h.size() ? nlohmann::ordered_json(h[state.selected].name)
                                                                  : nlohmann::ordered_json(nullptr);
  j["dirty"] = state.dirty;
  j["factorChainT"] = lessons::stateOf<lessons::FactorChainState>(state).t;
  const lessons::StoryState& story = lessons::stateOf<lessons::StoryState>(state);
  j["story"] = {{"step", story.step + 1}, {"steps", lessons::storySteps().size()}, {"presenting", story.presenting}};
  j["textSizePercent"] = state.textSizePercent;
  j["language"] = std::string(text::languageName(state.language));
  nlohmann::ordered_json world = nlohmann::ordered_json::object();
  for (NodeIndex i = 0; i < h.size() && static_cast<std::size_t>(i) < state.world.world.size(); ++i) {
    const Mat4<float>& m = state.world.world[static_cast<std::size_t>(i)];
    nlohmann::ordered_json columns = nlohmann::ordered_json::array();  // column-major, like the matrix
    for (int c = 0; c < 4; ++c) columns.push_back({m[c][0], m[c][1], m[c][2], m[c][3]});
    world[h[i].name] = columns;
  }
  j["world"] = world;
  j["status"] = state.status;
  j["popup"] = state.shownPopup;           // the ID of the modal open on the last frame, "" for none
  j["quitRequested"] = state.requests.quit;
  j["frames"] = state.frameIndex;          // frames drawn, the warm-up frame included
  // How the view's text was fitted: sizes in framebuffer pixels, the lines as drawn.
  nlohmann::ordered_json viewText = nlohmann::ordered_json::array();
  const auto fitted = [](const render::FittedText& f) {
    return nlohmann::ordered_json{{"px", f.sizePx},          {"lineHeight", f.lineHeightPx}, {"lines", f.lines},
                                  {"compact", f.compact},     {"wrapped", f.wrapped},         {"dropped", f.dropped}};
  };
  for (const render::PanelTextReport& r : state.viewText) viewText.push_back({{"caption", fitted(r.caption)}, {"band", fitted(r.band)}});
  j["viewText"] = viewText;
  if (state.selection.valid) {
    // The Polar tab's ||Q_{i+1} - Q_i||, as core's polarDecompose returned them.
    const lessons::PolarState& polar = lessons::stateOf<lessons::PolarState>(state);
    j["polarStepNorms"] = {{"plain", polar.plain.stepNorms}, {"scaled", polar.scaled.stepNorms}};
    j["polarStep"] = polar.step;
  }
  if (state.selection.valid) j["snuggleIndex"] = lessons::stateOf<lessons::SnuggleState>(state).snuggled.snuggleIndex;  // the Snuggle tab's choice
  return writeFileAtomically(path, j.dump(2) + "\n").error;
}

}  // namespace skewlab::gui
