/// The `poinsot` command line: subcommands register themselves (command_registry.h); main
/// parses, runs, and maps errors to exit codes: 0 success, 2 bad input or usage (one line on
/// stderr naming the problem), 1 an internal failure (a solver that failed on valid input).

#include "command_registry.h"

#include <poinsot/geometry/error.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <string_view>

namespace poinsot::apps {
std::vector<Command>& registered_commands() {
  static std::vector<Command> commands;
  return commands;
}

namespace {

/// returns the names of the subcommands under `parent` ("" for the top level), comma-separated.
std::string command_names(const std::vector<Command>& commands, const std::string& parent) {
  std::string names;
  for (const Command& command : commands) {
    const std::string name = parent.empty() && !command.parent.empty() ? command.parent : command.name;
    if ((parent.empty() || command.parent == parent) && names.find(name) == std::string::npos)
      names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}

bool is_command(const std::vector<Command>& commands, const std::string& parent, const std::string& word) {
  return std::any_of(commands.begin(), commands.end(), [&](const Command& c) {
    return parent.empty() ? (c.parent.empty() ? c.name == word : c.parent == word) : (c.parent == parent && c.name == word);
  });
}

/// returns the one-line message for an unknown subcommand word in `argv`, or "".
std::string unknown_command(const std::vector<Command>& commands, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  const std::string word = argv[1];
  if (!is_command(commands, "", word))
    return "unknown command '" + word + "' (commands: " + command_names(commands, "") + ")";
  const bool has_children = std::any_of(commands.begin(), commands.end(), [&](const Command& c) { return c.parent == word; });
  if (has_children && argc == 2) return "'" + word + "' needs a command (" + command_names(commands, word) + ")";
  if (has_children && argc >= 3 && argv[2][0] != '-' && !is_command(commands, word, argv[2]))
    return "unknown command '" + word + " " + argv[2] + "' (" + word + " commands: " + command_names(commands, word) + ")";
  return "";
}

/// returns `message` on one line with control characters escaped (`\n`, `\x1b` ...), so that
/// an input's bytes quoted in a message cannot break the line or drive the terminal.
std::string one_line(std::string_view message) {
  std::string text;
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') text += "\\n";
    else if (c == '\r') text += "\\r";
    else if (c == '\t') text += "\\t";
    else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      text += escaped;
    } else {
      text += c;
    }
  }
  return text;
}

/// flushes standard output; returns false (after one line on stderr) when writing failed
/// (a full disk, a closed pipe), so that a lost result is never reported as success.
bool flush_standard_output() {
  std::cout.flush();
  errno = 0;
  if (std::fflush(stdout) == 0 && !std::ferror(stdout) && std::cout.good()) return true;
  std::cerr << "poinsot: error: writing standard output failed" << (errno != 0 ? std::string(": ") + std::strerror(errno) : "")
            << "\n";
  return false;
}

}  // namespace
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
  if (const std::string message = unknown_command(commands, argc, argv); !message.empty()) {
    std::cerr << "poinsot: error: " << one_line(message) << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "poinsot: error: " << one_line(e.what()) << "\n";
    return 2;
  }
  try {
    const int status = run ? run() : 2;
    return flush_standard_output() ? status : 1;
  } catch (const poinsot::Solver_failure& e) {
    std::cerr << "poinsot: solver failure: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const poinsot::Error& e) {
    std::cerr << "poinsot: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "poinsot: internal error: " << one_line(e.what()) << "\n";
    return 1;
  }
}
