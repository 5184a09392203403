#include "scene.hpp"

#include <array>

namespace skewlab {
namespace {

Transform trs(Vec3<float> position, Vec3<float> eulerDeg, Vec3<float> scale) {
  return {position, quatFromEulerXYZ(Vec3<float>(radians(eulerDeg.x), radians(eulerDeg.y), radians(eulerDeg.z))),
          scale};
}

Scene abcWith(std::string name, Vec3<float> scaleA, float rotationBDeg) {
  Scene s{std::move(name), {}};
  s.hierarchy.add("A", "", trs({0, 0, 0}, {0, 0, 0}, scaleA), Shape{1.0f, 1.0f});
  s.hierarchy.add("B", "A", trs({2, 2, 0}, {0, 0, rotationBDeg}, {1, 1, 1}), Shape{1.5f, 1.0f});
  s.hierarchy.add("C", "", trs({0, 0, 0}, {0, 0, 0}, {1, 1, 1}), Shape{0.5f, 0.5f});
  return s;
}

Scene mirror() {
  Scene s{"mirror", {}};
  s.hierarchy.add("P", "", trs({0, 0, 0}, {0, 0, 0}, {-1, 1, 1}), Shape{1.0f, 1.0f});
  s.hierarchy.add("Q", "P", trs({2, 1, 0}, {0, 0, 30}, {1.5f, 1, 1}), Shape{1.0f, 0.6f});
  return s;
}

Scene deep() {
  Scene s{"deep", {}};
  std::string parent;
  for (int i = 0; i < 8; ++i) {
    const std::string name = "N" + std::to_string(i);
    const Vec3<float> position = i == 0 ? Vec3<float>(0) : Vec3<float>(1.2f, 0.3f, 0);
    s.hierarchy.add(name, parent, trs(position, {0, 0, 20}, {1.25f, 0.85f, 1}), Shape{1.0f, 0.5f});
    parent = name;
  }
  return s;
}

}  // namespace

std::span<const std::string_view> presetNames() {
  static constexpr std::array<std::string_view, 6> names{"abc", "uniform", "mirror", "deep", "near-singular",
                                                         "snuggle-45"};
  return names;
}

std::optional<Scene> makePreset(std::string_view name) {
  if (name == "abc") return abcWith("abc", {2, 1, 1}, 38.0f);
  if (name == "uniform") return abcWith("uniform", {2, 2, 2}, 38.0f);
  if (name == "mirror") return mirror();
  if (name == "deep") return deep();
  if (name == "near-singular") return abcWith("near-singular", {2, 1e-3f, 1}, 38.0f);
  if (name == "snuggle-45") return abcWith("snuggle-45", {2, 1, 1}, 45.0f);
  return std::nullopt;
}

}  // namespace skewlab
