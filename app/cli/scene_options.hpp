#pragma once
// Scene selection and parameter edits shared by `world`, `policies`, `render` and `app`:
//   --scene abc|PATH, --set NODE.FIELD=VALUE, --sweep NODE.FIELD=FROM:TO:STEPS, --mode POLICY,
// defined once (addSceneOptions) for every command's Parser, and what their values mean.
// What it does NOT do: evaluate or print anything.
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include <memory>
#include <optional>

#include <string>
#include <string_view>
#include <vector>

namespace skewlab::cli {

class Parser;

/// The shared scene flags as given (the values are checked when the scene is known, except --mode).
struct SceneArguments {
  std::optional<std::string> scene;  // unset: the command's default (abc), or none for `policies`
  std::optional<std::string> mode;   // checked by checkPolicy as parsed; unset: effectiveMode's choice
  std::vector<std::string> sets;     // in order
  std::optional<std::string> sweep;
};

/// Which of the shared flags a command takes.
enum SceneFlag : unsigned { kSceneFlag = 1, kModeFlag = 2, kSetFlag = 4, kSweepFlag = 8 };

/// Defines the shared flags named by `flags` (SceneFlag bits) on `parser`, storing into `into`.
/// `sceneDefault` ends --scene's help line ("default abc").
void addSceneOptions(Parser& parser, SceneArguments& into, unsigned flags, std::string_view sceneDefault = "default abc");

/// The --scene value (or `fallback`) resolved, with the --set assignments applied in order.
Scene sceneFromArguments(const SceneArguments& arguments, std::string_view fallback = "abc");

/// A preset name (see skewlab::presetNames) or a scene file path. Throws InputError for a file that
/// cannot be read or is invalid, UsageError for a name that is neither a preset nor an existing file.
Scene resolveScene(std::string_view spec);

/// A settable parameter: NODE.FIELD[.COMPONENT], e.g. B.rotation.z, A.scale, B.shape.width.
/// FIELD is position, rotation (Euler XYZ degrees), scale, shape or inherit; COMPONENT is x|y|z
/// (width|height for shape; inherit has none). Without a component the value is a comma list (a
/// single number for scale or shape means "all components"); inherit's value is a policy name.
struct ParameterRef {
  std::string node;
  std::string field;
  std::string component;  // empty: the whole field
  std::string text() const;
};

/// Parses NODE.FIELD[.COMPONENT] and checks that the node exists in the scene. Throws UsageError.
ParameterRef parseParameter(std::string_view text, const Scene& scene);

/// Sets a parameter to the given numbers (one per component, or one for a whole scale/shape).
/// Throws UsageError for a wrong count or an invalid value (a shape size <= 0).
void setParameter(Scene& scene, const ParameterRef& ref, const std::vector<double>& values);

/// Applies one --set assignment "NODE.FIELD[.COMPONENT]=VALUE[,VALUE...]". Throws UsageError.
void applySet(Scene& scene, std::string_view assignment);

/// --sweep NODE.FIELD.COMPONENT=FROM:TO:STEPS: STEPS values from FROM to TO inclusive (STEPS = 1: FROM).
struct SweepSpec {
  ParameterRef parameter;
  double from = 0;
  double to = 0;
  int steps = 0;
  double valueAt(int step) const { return steps == 1 ? from : from + (to - from) * step / (steps - 1); }
};

/// Parses a sweep; the parameter must name a single component. Throws UsageError.
SweepSpec parseSweep(std::string_view text, const Scene& scene);

/// The policy a command evaluates with: `mode` when the user gave --mode, else the scene file's
/// "policy", else "chain".
std::string effectiveMode(const std::optional<std::string>& mode, const Scene& scene);

/// makePolicy(mode) with the nodes' inherit overrides applied (skewlab::applyNodeInherit). Throws
/// UsageError naming the node, both policies and both families when an override (from --set, or a
/// file's under another --mode) is not of the mode's family.
std::unique_ptr<InheritancePolicy<float>> makeScenePolicy(const Scene& scene, std::string_view mode);

/// Checks a policy name against skewlab::policyCatalog(). Throws UsageError listing the valid names.
std::string checkPolicy(std::string_view name);

/// "chain|trs|..." from the catalogue, for help texts.
std::string policyNamesJoined(std::string_view separator);

}  // namespace skewlab::cli
