/// The `poinsot` command line: subcommands register themselves (command_registry.h); main
/// parses, runs, and maps errors to exit codes: 0 success, 2 bad input or usage (one line on
/// stderr naming the problem), 1 an internal failure (a solver that failed on valid input).

#include "command_registry.h"

#include <poinsot/geometry/error.h>

#include <algorithm>
#include <iostream>
#include <map>

namespace poinsot::apps {
std::vector<Command>& registered_commands() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace poinsot::apps

int main(int argc, char** argv) {
  using namespace poinsot::apps;
  CLI::App app{"poinsot: exact-geometry grasp and fixture analysis and synthesis"};
  app.require_subcommand(1);
  std::vector<Command> commands = registered_commands();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return std::tie(a.parent, a.name) < std::tie(b.parent, b.name); });
  std::map<std::string, CLI::App*> parents;
  std::function<int()> run;
  for (const Command& command : commands) {
    CLI::App* parent = &app;
    if (!command.parent.empty()) {
      auto [it, inserted] = parents.try_emplace(command.parent, nullptr);
      if (inserted) {
        it->second = app.add_subcommand(command.parent, command.parent + " subcommands");
        it->second->require_subcommand(1);
      }
      parent = it->second;
    }
    CLI::App* sub = parent->add_subcommand(command.name, command.description);
    auto runner = command.setup(*sub);
    sub->callback([&run, runner] { run = runner; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "poinsot: error: " << e.what() << "\n";
    return 2;
  }
  try {
    return run ? run() : 2;
  } catch (const poinsot::Solver_failure& e) {
    std::cerr << "poinsot: solver failure: " << e.what() << "\n";
    return 1;
  } catch (const poinsot::Error& e) {
    std::cerr << "poinsot: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "poinsot: internal error: " << e.what() << "\n";
    return 1;
  }
}
