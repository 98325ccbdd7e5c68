// ltt list: every registered domain (with its feature views), learner and teacher, with
// their parameters and defaults: the registry's table, the same one the CLI and the
// experiment loader check names against.
#include <iostream>

#include "commands.h"
#include "ltt/registry/registry.h"

namespace ltt::cli {

void AddList(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "list", "List the domains, feature views, learners and teachers, with their parameters");
  cmd->callback([] { std::cout << DescribeRegistry(); });
}

}  // namespace ltt::cli
