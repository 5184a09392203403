// skewlab_gui_dev: `skewlab app` as its own executable (development and the GUI tests), with the
// same exit codes and one-line errors as the skewlab dispatcher.
#include "gui/app_command.hpp"

#include "cli/args.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  try {
    return skewlab::gui::runAppCommand(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const skewlab::cli::UsageError& e) {
    std::cerr << "skewlab app: " << e.what() << " (see 'skewlab app --help')\n";
    return skewlab::cli::kExitUsage;
  } catch (const skewlab::cli::InputError& e) {
    std::cerr << "skewlab: " << e.what() << "\n";
    return skewlab::cli::kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "skewlab: internal error: " << e.what() << "\n";
    return 70;
  }
}
