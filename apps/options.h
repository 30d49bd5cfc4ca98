#pragma once
/// \file options.h
/// Command-line options with documented ranges, checked on the text the user typed (before
/// CLI11 converts it, so that "-1" is not wrapped to 2^64 - 1 and "4294967296" is not
/// truncated): a value outside the range, a sign on an unsigned option or a non-number is a
/// one-line usage error (exit 2) naming the option.

#include <poinsot/geometry/error.h>

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <exception>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

namespace poinsot::apps {

/// The most worker threads a command starts (more would only exhaust memory: TBB arenas).
inline constexpr int max_threads = 256;

/// The --help note of every command that reads meshes on which side of an open mesh is its
/// inside (issue 11; io/mesh_io.h, README "Meshes").
inline constexpr const char* open_mesh_winding_note =
    "Meshes: closed parts are turned outward. An open mesh, or an open part of one, keeps its file's "
    "winding: its inward side, where the contact normals point, is the side from which its triangles' "
    "corners turn clockwise (a warning says when parts are wound against each other).";

/// returns a validator accepting decimal integers of type `T` in [low, high].
template <class T>
CLI::Validator integer_range(T low, T high) {
  static_assert(std::is_integral_v<T>);
  const std::string range = "[" + std::to_string(low) + ", " + std::to_string(high) + "]";
  return CLI::Validator(
      [low, high, range](std::string& text) -> std::string {
        T value{};
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (error == std::errc::result_out_of_range || (error == std::errc{} && stop == end && (value < low || value > high)))
          return "'" + text + "' is outside " + range;
        if (error != std::errc{} || stop != end) return "'" + text + "' is not an integer in " + range;
        return {};
      },
      "INT in " + range);
}

/// adds an integer option of range [low, high].
template <class T>
CLI::Option* add_integer_option(CLI::App& command, const std::string& name, T& variable, T low, T high,
                                const std::string& help) {
  return command.add_option(name, variable, help)->check(integer_range<T>(low, high))->capture_default_str();
}

/// adds `--seed` (0 to 2^64 - 1).
inline CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& help) {
  return add_integer_option<std::uint64_t>(command, "--seed", seed, 0, std::numeric_limits<std::uint64_t>::max(), help);
}

/// adds `--threads` (0: all cores, up to `max_threads`).
inline CLI::Option* add_threads_option(CLI::App& command, int& threads) {
  return add_integer_option(command, "--threads", threads, 0, max_threads, "worker threads (0: all cores)");
}

/// returns a validator refusing an empty string (an output path given as "").
inline CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "an empty path" : ""; }, "PATH");
}

/// returns the number `text` holds in full (std::stod; "1e3", "-0.5"); throws `Error`
/// "WHAT: 'TEXT' is not a finite number" otherwise, or when it is not finite.
inline double number_from_text(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) throw Error(what + ": '" + text + "' is not a finite number");
  return value;
}

/// returns the comma-separated numbers of `text` ("1,2.5,-3"), each as `number_from_text`.
inline std::vector<double> numbers_from_text(const std::string& text, const std::string& what) {
  std::vector<double> numbers;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    numbers.push_back(number_from_text(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), what));
    if (comma == std::string::npos) return numbers;
    start = comma + 1;
  }
}

}  // namespace poinsot::apps
