/// The built-in hands (io/hand_json.h): `data/hands/*.json` as embedded at build time
/// (builtin_hand_files.h), looked up by name, and the name-or-file choice of the command line.

#include "builtin_hand_files.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/hand_json.h>

#include <system_error>

namespace poinsot {
namespace {

std::string valid_names() {
  std::string list;
  for (const std::string& name : builtin_hand_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

const Embedded_file* find_builtin(std::string_view name) {
  for (const Embedded_file& file : builtin_hand_files())
    if (file.name == name) return &file;
  return nullptr;
}

}  // namespace

std::vector<std::string> builtin_hand_names() {
  std::vector<std::string> names;
  for (const Embedded_file& file : builtin_hand_files()) names.emplace_back(file.name);
  return names;
}

std::string_view builtin_hand_text(std::string_view name) {
  const Embedded_file* file = find_builtin(name);
  if (!file)
    throw Error("no built-in hand called '" + std::string(name) + "' (the built-in hands are " + valid_names() + ")");
  return file->text;
}

Hand builtin_hand(std::string_view name) {
  const std::string_view text = builtin_hand_text(name);
  // Built-in hands have primitive shapes only: no mesh path to resolve.
  return parse_hand(text, "data/hands/" + std::string(name) + ".json", {});
}

Hand hand_by_name_or_file(std::string_view name_or_path) {
  if (find_builtin(name_or_path)) return builtin_hand(name_or_path);
  const std::filesystem::path path(name_or_path);
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    throw Error("'" + std::string(name_or_path) + "' is neither a built-in hand (" + valid_names() +
                ") nor a hand file");
  return load_hand(path);
}

}  // namespace poinsot
