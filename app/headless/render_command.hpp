#pragma once
// `skewlab render`: lesson frames rendered headlessly (OSMesa) to PNG files for slides and docs.
// It does: parse the render flags, evaluate the scene with core policies, build FrameDescs and
// hand them to HeadlessRenderer. It does NOT draw (app/render) or own the GL context details.
#include <string>
#include <vector>

namespace skewlab::headless {

/// Runs `skewlab render ARGS` and returns the exit code (usage errors are thrown as cli::UsageError).
int runRenderCommand(std::vector<std::string> args);

std::string renderHelp();

}  // namespace skewlab::headless
