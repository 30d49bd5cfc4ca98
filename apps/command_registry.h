#pragma once
/// \file command_registry.h
/// Subcommands of the `poinsot` executable register themselves: each `apps/<name>.cpp`
/// defines one static `Command_registration`, so adding a subcommand touches no shared file.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace poinsot::apps {

/// Adds the subcommand's options to `command` and returns the function that runs it (the
/// exit status it returns is the program's). Bad input is reported by throwing
/// `poinsot::Error`, which main maps to a one-line message and exit status 2.
using Command_setup = std::function<std::function<int()>(CLI::App& command)>;

struct Command {
  std::string parent;  ///< "" for a top-level subcommand, "bench" for `poinsot bench NAME`
  std::string name;
  std::string description;
  Command_setup setup;
};

std::vector<Command>& registered_commands();

struct Command_registration {
  Command_registration(std::string parent, std::string name, std::string description, Command_setup setup) {
    registered_commands().push_back({std::move(parent), std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace poinsot::apps
