// `check2d` and `check3d` read JSON Lines on a thread of their own while another decides and
// writes (`--threads 2`, apps/problem_context.h `Read_ahead`; issue 11 Throughput): the
// output bytes, the message and the exit status are those of one thread, for good files and
// for every kind of bad line (a malformed or invalid problem, the other dimension, a NUL
// byte), where the bad line falls early or after batches were reused, with and without
// `--skip-bad` and `--brief`, into a pipe and into a regular file.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using poinsot::testing::read_text;

const std::string fc_line =
    R"({"dimension":2,"mu":0.3,"contacts":[{"point":[1,0],"normal":[-1,0]},{"point":[-1,0],"normal":[1,0]},)"
    R"({"point":[0,1],"normal":[0,-1]},{"point":[0,-1],"normal":[0,1]}]})";
const std::string not_fc_line =
    R"({"dimension":2,"mu":0.1,"name":"pair","contacts":[{"point":[1,0],"normal":[-1,0.2]},{"point":[-1,0.5],"normal":[1,0]}]})";
const std::string zero_normal_line =
    R"({"dimension":2,"mu":0.3,"contacts":[{"point":[1,0],"normal":[0,0]},{"point":[0,1],"normal":[0,-1]}]})";
const std::string malformed_line = R"({"dimension":2,"mu":0.3,"contacts":[{"point":[1,0])";
const std::string spatial_line =
    R"({"dimension":3,"mu":0.5,"contacts":[{"point":[1,0,0],"normal":[-1,0,0]},{"point":[-1,0,0],"normal":[1,0,0]},)"
    R"({"point":[0,1,0],"normal":[0,-1,0]},{"point":[0,-1,0],"normal":[0,1,0]}]})";

class ReadAheadCli : public poinsot::testing::Cli_test {
 protected:
  /// `count` planar lines (FC and not, alternating by threes, a blank line now and then) with
  /// `bad` at the 1-based line numbers in `at`.
  std::string grasps(const std::string& name, int count, const std::vector<std::pair<int, std::string>>& bad = {}) {
    std::string text;
    for (int line = 1; line <= count; ++line) {
      std::string content = line % 97 == 0 ? std::string() : (line % 3 == 0 ? not_fc_line : fc_line);
      for (const auto& [at, replacement] : bad)
        if (at == line) content = replacement;
      text += content + "\n";
    }
    return file(name, text);
  }

  /// expects `check2d ARGUMENTS` (or check3d) to print, say and exit the same with one thread
  /// and with two, into a pipe and into a file; returns the one-thread run.
  poinsot::testing::Cli_run expect_same(const std::string& arguments) {
    const auto one = run(arguments + " --threads 1");
    for (const std::string threads : {"2"}) {
      const auto more = run(arguments + " --threads " + threads);
      EXPECT_EQ(more.status, one.status) << arguments << " --threads " << threads;
      EXPECT_EQ(more.err, one.err) << arguments << " --threads " << threads;
      EXPECT_TRUE(more.out == one.out) << arguments << " --threads " << threads << ": the output differs";
    }
    const std::string into = (m_dir / "out.jsonl").string();
    const auto filed = run(arguments + " --threads 2 > '" + into + "'");
    EXPECT_EQ(filed.status, one.status) << arguments;
    EXPECT_EQ(filed.err, one.err) << arguments;
    EXPECT_TRUE(read_text(into) == one.out) << arguments << ": the file differs";
    return one;
  }
};

TEST_F(ReadAheadCli, GoodFilesGiveTheBytesOfOneThread) {
  // more lines than the batches in flight hold (8 of 1 024): their storage is reused
  const std::string input = grasps("good.jsonl", 10000);
  for (const std::string options : {"", " --brief", " --brief --method rayshoot"}) {
    const auto one = expect_same("check2d '" + input + "'" + options);
    EXPECT_EQ(one.status, 0) << one.err;
    EXPECT_EQ(one.lines().size(), 10000u - 10000u / 97u) << options;
  }
  // every method; the cores this process may use (0); fewer problems than one batch, and one
  const std::string few = grasps("few.jsonl", 300);
  const auto all = run("check2d '" + few + "' --method all --brief --threads 1");
  EXPECT_EQ(all.status, 0) << all.err;
  EXPECT_TRUE(run("check2d '" + few + "' --method all --brief --threads 0").out == all.out);
  EXPECT_TRUE(run("check2d '" + few + "' --method all --brief --threads 3").out == all.out);
  EXPECT_EQ(expect_same("check2d '" + grasps("few.jsonl", 10) + "' --brief").lines().size(), 10u);
  EXPECT_EQ(expect_same("check2d '" + file("one.json", fc_line) + "'").lines().size(), 1u);
}

TEST_F(ReadAheadCli, BadLinesEarlyAndLateGiveTheMessageOfOneThread) {
  for (const int at : {1, 1025, 9999}) {
    for (const std::string& bad : {zero_normal_line, malformed_line, spatial_line}) {
      // a malformed first line makes the input one JSON object, bad as a whole
      if (at == 1 && bad == malformed_line) continue;
      const std::string input = grasps("bad.jsonl", 10000, {{at, bad}});
      const auto stopped = expect_same("check2d '" + input + "' --brief");
      EXPECT_EQ(stopped.status, 2);
      EXPECT_THAT(stopped.err, HasSubstr("line " + std::to_string(at)));
      EXPECT_TRUE(stopped.out.empty());
      const auto skipped = expect_same("check2d '" + input + "' --brief --skip-bad");
      EXPECT_EQ(skipped.status, 2);
      EXPECT_THAT(skipped.out, HasSubstr("{\"line\":" + std::to_string(at) + ",\"error\":"));
    }
  }
  // a dimension error before a malformed line: the malformed line is reported, as one thread
  // reads the whole file first
  const std::string both = grasps("both.jsonl", 10000, {{10, spatial_line}, {9500, malformed_line}});
  EXPECT_THAT(expect_same("check2d '" + both + "'").err, HasSubstr("line 9500"));
}

TEST_F(ReadAheadCli, ANulByteStopsTheFileEvenWithSkipBad) {
  std::string text = read_text(grasps("lines.jsonl", 10000, {{50, zero_normal_line}}));
  text.insert(text.size() - 200, 1, '\0');
  const std::string input = file("nul.jsonl", text);
  for (const std::string options : {"", " --skip-bad"}) {
    const auto stopped = expect_same("check2d '" + input + "' --brief" + options);
    EXPECT_EQ(stopped.status, 2);
    EXPECT_TRUE(stopped.out.empty());
  }
}

TEST_F(ReadAheadCli, Check3dReadsAheadToo) {
  std::string text;
  for (int line = 1; line <= 1200; ++line) text += (line == 700 ? fc_line : spatial_line) + "\n";
  const std::string input = file("spatial.jsonl", text);
  EXPECT_EQ(expect_same("check3d '" + input + "' --brief").status, 2);
  EXPECT_EQ(expect_same("check3d '" + input + "' --brief --skip-bad").lines().size(), 1200u);
}

TEST_F(ReadAheadCli, ThreadCountsOutsideTheRangeAreRefused) {
  const std::string input = grasps("few.jsonl", 3);
  for (const std::string threads : {"-1", "257", "x"}) {
    const auto refused = run("check2d '" + input + "' --threads " + threads);
    EXPECT_EQ(refused.status, 2) << threads;
    EXPECT_TRUE(refused.out.empty()) << threads;
  }
}

}  // namespace
