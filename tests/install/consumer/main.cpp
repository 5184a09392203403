// Prints B's x/y angle in the abc preset under the matrix chain: 126.04 when the install works.
#include <skewlab/diagnostics.hpp>
#include <skewlab/policy.hpp>
#include <skewlab/scene.hpp>

#include <cstdio>

int main() {
  const skewlab::Scene abc = *skewlab::makePreset("abc");
  const auto world = skewlab::evaluateWorld(abc.hierarchy, "chain").world;
  std::printf("%.2f\n", double(skewlab::diagnoseBasis(world[*abc.hierarchy.find("B")]).angleXYDeg));
}
