// skewlab's entry point: everything happens in cli::runSkewlab.
#include "cli/commands.hpp"

int main(int argc, char** argv) { return skewlab::cli::runSkewlab(std::vector<std::string>(argv + 1, argv + argc)); }
