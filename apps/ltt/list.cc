// ltt list: every registered domain (with its feature views), learner and teacher, with
// their parameters and defaults: the registry's table, the same one the CLI and the
// experiment loader check names against. `ltt list --domains` prints only the domains'
// names, one a line, for scripts that loop over every domain (the golden playthroughs).
#include <iostream>
#include <memory>

#include "commands.h"
#include "ltt/registry/registry.h"

namespace ltt::cli {

void AddList(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "list", "List the domains, feature views, learners and teachers, with their parameters");
  auto names_only = std::make_shared<bool>(false);
  cmd->add_flag("--domains", *names_only, "Print only the registered domains' names, one a line");
  cmd->callback([names_only] {
    if (!*names_only) {
      std::cout << DescribeRegistry();
      return;
    }
    for (const std::string& name : DomainNames()) std::cout << name << '\n';
  });
}

}  // namespace ltt::cli
