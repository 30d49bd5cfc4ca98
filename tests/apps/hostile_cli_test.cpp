// Hostile command lines and output targets (issue 11): every count option has a range and a
// one-line error (no wrap-around of "-1", no truncation of 2^32), unknown commands are named,
// outputs that are not regular files are refused, symbolic links are written through, several
// pictures are written all or none, and a failed write on stdout is not a success. Every
// special file here is made in the test's own temporary directory.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string data = std::string(POINSOT_DATA_DIR) + "/";

class HostileCli : public poinsot::testing::Cli_test {
 protected:
  /// runs and expects exit 2, nothing on stdout, and one stderr line containing `message`
  void expect_usage_error(const std::string& arguments, const std::string& message) {
    const poinsot::testing::Cli_run result = run(arguments);
    EXPECT_EQ(result.status, 2) << arguments;
    EXPECT_EQ(result.out, "") << arguments;
    EXPECT_THAT(result.err, HasSubstr(message)) << arguments;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
};

TEST_F(HostileCli, CountOptionsHaveRanges) {
  const std::string mesh = "'" + data + "missing.obj'";  // never read: the options fail first
  expect_usage_error("contacts " + mesh + " --count -1", "--count: '-1' is outside [1, 1000000000]");
  expect_usage_error("contacts " + mesh + " --count 4294967296", "--count: '4294967296' is outside");
  expect_usage_error("contacts " + mesh + " --threads 1000000000", "--threads: '1000000000' is outside [0, 256]");
  expect_usage_error("contacts " + mesh + " --threads -1", "--threads: '-1' is outside");
  expect_usage_error("contacts " + mesh + " --best -1", "--best");
  expect_usage_error("contacts " + mesh + " --top -1", "--top");
  expect_usage_error("contacts " + mesh + " --seed -1", "--seed: '-1' is not an integer");
  expect_usage_error("contacts " + mesh + " --seed 99999999999999999999", "--seed: '99999999999999999999' is outside");
  expect_usage_error("contacts " + mesh + " --count 12abc", "--count: '12abc' is not an integer");
  expect_usage_error("check3d '" + data + "liu_3d.jsonl' --edges 100000000", "--edges: '100000000' is outside [3, 1024]");
  expect_usage_error("synth2d --ellipse 2,1 --contacts 0", "--contacts: '0' is outside [2, 100]");
  expect_usage_error("synth2d --ellipse 2,1 --contacts -3", "--contacts: '-3' is outside");
  expect_usage_error("synth2d --ellipse 2,1 --moves 0", "--moves: '0' is outside");
  expect_usage_error("synth2d --ellipse 2,1 --svg ''", "--svg: an empty path");
  expect_usage_error("bench rays --rays -1", "--rays: '-1' is outside");
}

TEST_F(HostileCli, UnknownCommandsAreNamed) {
  expect_usage_error("frobnicate", "unknown command 'frobnicate' (commands: ");
  expect_usage_error("bench frobnicate", "unknown command 'bench frobnicate' (bench commands: ");
  expect_usage_error("bench", "'bench' needs a command (");
}

TEST_F(HostileCli, OutputThatIsNotARegularFileIsRefused) {
  const std::string fifo = path("picture.svg");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_usage_error("check2d '" + data + "three_finger_bracket.json' --svg '" + fifo + "'", "is not a regular file");
  EXPECT_TRUE(fs::is_fifo(fifo));
  const std::string directory = path("folder.svg");
  fs::create_directory(directory);
  expect_usage_error("synth2d --ellipse 2,1 --svg '" + directory + "'", "is not a regular file (a directory)");
  EXPECT_TRUE(fs::is_directory(directory));
  expect_usage_error("check2d '" + data + "three_finger_bracket.json' --svg '" + path("no/such/dir.svg") + "'",
                     "does not exist");
}

TEST_F(HostileCli, SymbolicLinkIsWrittenThrough) {
  const std::string target = file("real.svg", "old");
  const std::string link = path("link.svg");
  fs::create_symlink("real.svg", link);
  const poinsot::testing::Cli_run result = run("check2d '" + data + "three_finger_bracket.json' --svg '" + link + "'");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_THAT(poinsot::testing::read_text(target), HasSubstr("<svg"));
}

TEST_F(HostileCli, SeveralPicturesAreWrittenAllOrNone) {
  // grasps.jsonl has several planar problems: OUT-<line>.svg each; one target is a directory
  const std::string base = path("out.svg");
  fs::create_directory(path("out-3.svg"));
  const poinsot::testing::Cli_run result = run("check2d '" + data + "grasps.jsonl' --svg '" + base + "'");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.out, "");
  EXPECT_FALSE(fs::exists(path("out-1.svg")));
  EXPECT_FALSE(fs::exists(path("out-2.svg")));
  for (const auto& entry : fs::directory_iterator(m_dir))  // and no temporary file is left
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(HostileCli, FailedWriteOnStandardOutputIsAnError) {
  const poinsot::testing::Cli_run full = run("check2d '" + data + "grasps.jsonl' > /dev/full");
  EXPECT_EQ(full.status, 1);
  EXPECT_THAT(full.err, HasSubstr("writing standard output failed"));
  const poinsot::testing::Cli_run closed = run("check2d '" + data + "grasps.jsonl' >&-");
  EXPECT_EQ(closed.status, 1);
}

TEST_F(HostileCli, NulBytesAndControlCharactersNeverPassSilently) {
  const std::string grasp = R"({"dimension":2,"mu":0.3,"contacts":[{"point":[0,1],"normal":[1,0]},{"point":[2,1],"normal":[-1,0]}]})";
  expect_usage_error("check2d '" + file("nul.json", grasp + std::string(1, '\0') + " garbage\n" + grasp + "\n") + "'",
                     "NUL byte at byte " + std::to_string(grasp.size() + 1) + " (line 1");
  // an unknown key holding ESC and a newline (as JSON escapes) is printed escaped, on one line
  const std::string key = R"({"dimension":2,"mu":0.3,"a\u001b[31m\nb":1,)" + grasp.substr(24);
  const poinsot::testing::Cli_run result = run("check2d '" + file("escape.json", key) + "'");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.err, HasSubstr(R"(unknown field "a\x1b[31m\nb")"));
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1);
  EXPECT_EQ(result.err.find('\x1b'), std::string::npos);
}

TEST_F(HostileCli, HugeCoordinatesAreDecidedAndErrorsNameTheLine) {
  // points 2e300 apart: r_max is 1e300, not an overflow to infinity
  const std::string far = file("far.jsonl",
      R"({"dimension":2,"mu":0.3,"contacts":[{"point":[0,1],"normal":[1,0]},{"point":[2,1],"normal":[-1,0]}]})" "\n"
      R"({"dimension":2,"mu":0.3,"contacts":[{"point":[0,1e300],"normal":[0,-1]},{"point":[0,-1e300],"normal":[0,1]}]})" "\n");
  for (const std::string method : {"geometric", "lp", "rayshoot", "hull"}) {
    const poinsot::testing::Cli_run result = run("check2d --method " + method + " '" + far + "'");
    ASSERT_EQ(result.status, 0) << method << ": " << result.err;
    const auto lines = result.json_lines();
    ASSERT_EQ(lines.size(), 2u);
    // an antipodal frictional pair is planar force closure at any scale (Nguyen 1988)
    EXPECT_EQ(lines[1]["closure"], "force_closure") << method;
  }
  // an error raised while deciding names the file and the line
  const std::string spread = file("spread.jsonl",
      R"({"dimension":2,"mu":0.3,"contacts":[{"point":[0,1],"normal":[1,0]},{"point":[2,1],"normal":[-1,0]}]})" "\n"
      R"({"dimension":2,"mu":0.3,"contacts":[{"point":[-1.7e308,0],"normal":[1,0]},{"point":[1.7e308,0],"normal":[-1,0]}]})" "\n");
  expect_usage_error("check2d '" + spread + "'", "spread.jsonl: line 2: ");
}

}  // namespace
