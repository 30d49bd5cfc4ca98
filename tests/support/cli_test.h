#pragma once
/// \file cli_test.h
/// Shared fixture of the command-line tests: a scratch directory per test, input files in
/// it, and `poinsot` (POINSOT_BINARY) run with stdout and stderr captured.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace poinsot::testing {

/// returns the whole content of a text file ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// What one run of the command printed, and its exit status (-1 if it did not exit).
struct Cli_run {
  int status = -1;
  std::string out, err;

  std::vector<std::string> lines() const {
    std::vector<std::string> result;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
  }
  std::vector<nlohmann::json> json_lines() const {
    std::vector<nlohmann::json> result;
    for (const std::string& line : lines()) result.push_back(nlohmann::json::parse(line));
    return result;
  }
};

/// A scratch directory per test (named after the suite and test), removed afterwards.
class Cli_test : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = std::filesystem::temp_directory_path() /
            ("poinsot_" + std::string(info->test_suite_name()) + "_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(m_dir);
    std::filesystem::create_directories(m_dir);
  }
  void TearDown() override { std::filesystem::remove_all(m_dir); }

  /// writes `content` to `name` in the scratch directory and returns its path.
  std::string file(const std::string& name, const std::string& content) {
    const std::filesystem::path path = m_dir / name;
    std::ofstream(path) << content;
    return path.string();
  }

  /// runs `poinsot ARGUMENTS` (a shell fragment), optionally with `input_file` on stdin.
  Cli_run run(const std::string& arguments, const std::string& input_file = "") {
    const std::filesystem::path err = m_dir / "stderr.txt";
    std::string command = std::string("'") + POINSOT_BINARY + "' " + arguments + " 2> '" + err.string() + "'";
    if (!input_file.empty()) command += " < '" + input_file + "'";
    Cli_run result;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) result.out.append(buffer, n);
    const int status = ::pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.err = read_text(err);
    return result;
  }

  /// expects what bad input gives: exit status 2, nothing on stdout, one line on stderr
  /// starting "poinsot: error: " and containing `message`.
  static void expect_bad_input(const Cli_run& run, const std::string& message) {
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(run.err.rfind("poinsot: error: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << "expected '" << message << "' in: " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  }

  std::filesystem::path m_dir;
};

}  // namespace poinsot::testing
