#pragma once
// app_command: `skewlab app`, the interactive teaching app (GLFW window) and its scripted,
// headless twin (--frames N). Throws cli::UsageError (exit 2) for bad flags and cli::InputError
// (exit 1) for unreadable files or a failed run; skewlab's dispatcher turns them into one line.
#include <string>
#include <vector>

namespace skewlab::gui {

/// Runs `skewlab app ARGS` (args exclude "app"). Returns the exit code.
int runAppCommand(std::vector<std::string> args);

}  // namespace skewlab::gui
