// web_main: the browser build's main: `skewlab app` with the page's arguments (Module.arguments),
// through the same runAppCommand as the desktop, so the initial state is built the same way and
// errors are the same one line (on the console). It does NOT run frames: web_host.cpp does.
#include "gui/app_command.hpp"

#include "cli/args.hpp"

#include <string>
#include <vector>

int main(int argc, char** argv) {
  return skewlab::cli::runMappingErrors("skewlab app", [&] {
    return skewlab::gui::runAppCommand(std::vector<std::string>(argv + 1, argv + argc));
  });
}
