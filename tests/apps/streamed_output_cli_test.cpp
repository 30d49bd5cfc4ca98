// `check2d` and `check3d` write their lines into a regular-file standard output as they go
// (apps/problem_context.h `Standard_output`, issue 11 Throughput): the bytes are those of a
// pipe, and a bad line after megabytes of output still leaves nothing (the file is cut back
// to its length before, with `>` and `>>`); a file with data after the write position is not
// streamed into, so its data stays.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <filesystem>
#include <string>

namespace {

using ::testing::HasSubstr;
using poinsot::testing::read_text;

class StreamedOutputCli : public poinsot::testing::Cli_test {
 protected:
  /// `count` copies of a planar FC grasp (about 600 bytes of output each: more than one
  /// megabyte, the size written at a time, for 2 000 or more), then `last`.
  std::string planar_file(int count, const std::string& last) {
    std::string text;
    for (int i = 0; i < count; ++i)
      text += R"({"dimension":2,"mu":0.3,"contacts":[{"point":[1,0],"normal":[-1,0]},{"point":[-1,0],"normal":[1,0]},)"
              R"({"point":[0,1],"normal":[0,-1]},{"point":[0,-1],"normal":[0,1]}]})"
              "\n";
    return file("planar.jsonl", text + last);
  }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
};

const std::string bad_line = R"({"dimension":2,"mu":0.3,"contacts":[{"point":[1,0],"normal":[0,0]},{"point":[0,1],"normal":[0,-1]}]})";

TEST_F(StreamedOutputCli, AFileGetsTheBytesOfAPipe) {
  const std::string input = planar_file(4000, "");
  const auto piped = run("check2d '" + input + "'");
  ASSERT_EQ(piped.status, 0) << piped.err;
  ASSERT_GT(piped.out.size(), std::size_t(2) << 20);
  const auto filed = run("check2d '" + input + "' > '" + path("out.jsonl") + "'");
  ASSERT_EQ(filed.status, 0) << filed.err;
  EXPECT_TRUE(filed.out.empty());
  EXPECT_EQ(read_text(path("out.jsonl")), piped.out);
  // appended after what the file held
  file("appended.jsonl", "kept\n");
  ASSERT_EQ(run("check2d '" + input + "' >> '" + path("appended.jsonl") + "'").status, 0);
  EXPECT_EQ(read_text(path("appended.jsonl")), "kept\n" + piped.out);
}

TEST_F(StreamedOutputCli, ABadLineAfterMegabytesLeavesTheFileAsItWas) {
  const std::string input = planar_file(4000, bad_line + "\n");
  const auto truncated = run("check2d '" + input + "' > '" + path("out.jsonl") + "'");
  EXPECT_EQ(truncated.status, 2);
  EXPECT_THAT(truncated.err, HasSubstr("line 4001"));
  EXPECT_TRUE(std::filesystem::exists(path("out.jsonl")));
  EXPECT_EQ(std::filesystem::file_size(path("out.jsonl")), 0u);

  file("appended.jsonl", "kept\n");
  EXPECT_EQ(run("check2d '" + input + "' >> '" + path("appended.jsonl") + "'").status, 2);
  EXPECT_EQ(read_text(path("appended.jsonl")), "kept\n");

  // opened read-write at its start: streaming would overwrite its data, so it is not streamed
  file("read_write.jsonl", "data after the write position\n");
  EXPECT_EQ(run("check2d '" + input + "' 1<> '" + path("read_write.jsonl") + "'").status, 2);
  EXPECT_EQ(read_text(path("read_write.jsonl")), "data after the write position\n");

  // a dimension error found after the lines were decided and written
  const std::string spatial =
      R"({"dimension":3,"mu":0.5,"contacts":[{"point":[1,0,0],"normal":[-1,0,0]},{"point":[-1,0,0],"normal":[1,0,0]}]})";
  const std::string mixed = planar_file(4000, spatial + "\n");
  EXPECT_EQ(run("check2d '" + mixed + "' > '" + path("mixed.jsonl") + "'").status, 2);
  EXPECT_EQ(std::filesystem::file_size(path("mixed.jsonl")), 0u);
}

TEST_F(StreamedOutputCli, Check3dStreamsAndCutsBackToo) {
  std::string text;
  for (int i = 0; i < 3000; ++i)
    text += R"({"dimension":3,"mu":0.5,"contacts":[{"point":[1,0,0],"normal":[-1,0,0]},{"point":[-1,0,0],"normal":[1,0,0]},)"
            R"({"point":[0,1,0],"normal":[0,-1,0]},{"point":[0,-1,0],"normal":[0,1,0]}]})"
            "\n";
  const std::string good = file("spatial.jsonl", text);
  const auto piped = run("check3d '" + good + "'");
  ASSERT_EQ(piped.status, 0) << piped.err;
  ASSERT_GT(piped.out.size(), std::size_t(1) << 20);
  ASSERT_EQ(run("check3d '" + good + "' > '" + path("out.jsonl") + "'").status, 0);
  EXPECT_EQ(read_text(path("out.jsonl")), piped.out);

  const std::string bad = file("bad.jsonl", text + "{\"dimension\":3}\n");
  EXPECT_EQ(run("check3d '" + bad + "' > '" + path("bad_out.jsonl") + "'").status, 2);
  EXPECT_EQ(std::filesystem::file_size(path("bad_out.jsonl")), 0u);
  // --skip-bad writes every line and reports the bad one in its place
  EXPECT_EQ(run("check3d --skip-bad '" + bad + "' > '" + path("skipped.jsonl") + "'").status, 2);
  const std::string skipped = read_text(path("skipped.jsonl"));
  EXPECT_EQ(skipped.substr(0, piped.out.size()), piped.out);
  EXPECT_THAT(skipped.substr(piped.out.size()), HasSubstr("\"line\":3001,\"error\":"));
}

}  // namespace
