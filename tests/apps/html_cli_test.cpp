// `--html OUT.html` of the 3D commands (issue 15): the path is checked before any work (bad
// input, exit 2, nothing printed or written), and the page has one table row per result the
// command printed. The pages in a real browser: tests/viewer/check_viewer_pages.py.

#include "support/cli_test.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace {

using Json = nlohmann::json;

const char* cube_obj =
    "v -25 -25 -25\nv 25 -25 -25\nv 25 25 -25\nv -25 25 -25\nv -25 -25 25\nv 25 -25 25\nv 25 25 25\nv -25 25 25\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

std::size_t rows(const std::string& html) {
  std::size_t n = 0;
  for (std::size_t at = html.find("<tr data-result="); at != std::string::npos;
       at = html.find("<tr data-result=", at + 1))
    ++n;
  return n;
}

class HtmlCli : public poinsot::testing::Cli_test {
 protected:
  std::string command_on_cube(const std::string& command) {
    const std::string cube = file("cube.obj", cube_obj);
    if (command == "contacts") return "contacts '" + cube + "' --count 50";
    if (command == "synth3d") return "synth3d '" + cube + "' --steps 5";
    if (command == "grasp") return "grasp '" + cube + "' --hand parallel-jaw --postures 8";
    if (command == "fixture")
      return "fixture analyse '" + std::string(POINSOT_DATA_DIR) + "/fixtures/block-3-2-1.json'";
    return "check3d '" + std::string(POINSOT_DATA_DIR) + "/liu_3d.jsonl'";
  }
};

TEST_F(HtmlCli, BadPathIsRefusedBeforeAnyWork) {
  for (const char* command : {"contacts", "synth3d", "grasp", "fixture", "check3d"}) {
    for (const std::string& bad :
         {(m_dir / "page.glb").string(), (m_dir / "missing" / "page.html").string(), m_dir.string() + "/"}) {
      const poinsot::testing::Cli_run result = run(command_on_cube(command) + " --html '" + bad + "'");
      EXPECT_EQ(result.status, 2) << command << " " << bad << ": " << result.err;
      EXPECT_EQ(result.out, "") << command;
      EXPECT_NE(result.err.find(bad), std::string::npos) << command << ": " << result.err;
    }
    const poinsot::testing::Cli_run empty = run(command_on_cube(command) + " --html ''");
    EXPECT_EQ(empty.status, 2) << command;
  }
  EXPECT_FALSE(std::filesystem::exists(m_dir / "page.glb"));
}

TEST_F(HtmlCli, PageHasOneRowPerResult) {
  const std::string page = (m_dir / "page.html").string();
  {
    const poinsot::testing::Cli_run result = run(command_on_cube("grasp") + " --top 3 --seed 2 --html '" + page + "'");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(rows(poinsot::testing::read_text(page)), Json::parse(result.out)["grasps"].size());
  }
  {
    const poinsot::testing::Cli_run result = run(command_on_cube("contacts") + " --best 4 --html '" + page + "'");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(rows(poinsot::testing::read_text(page)), std::min<std::size_t>(4, result.lines().size()));
  }
  {
    const poinsot::testing::Cli_run result = run(command_on_cube("synth3d") + " --top 2 --html '" + page + "'");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(rows(poinsot::testing::read_text(page)), Json::parse(result.out)["layouts"].size());
  }
  {
    const poinsot::testing::Cli_run result = run(command_on_cube("check3d") + " --html '" + page + "'");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(rows(poinsot::testing::read_text(page)), result.lines().size());
  }
  {
    const poinsot::testing::Cli_run result = run(command_on_cube("fixture") + " --html '" + page + "'");
    ASSERT_EQ(result.status, 0) << result.err;
    const std::string html = poinsot::testing::read_text(page);
    EXPECT_EQ(rows(html), 1u);
    // locators and clamps coloured by role, reaction arrows: a legend entry each
    for (const char* role : {"locators", "clamps", "reactions"})
      EXPECT_NE(html.find(std::string("</i>") + role), std::string::npos) << role;
  }
}

TEST_F(HtmlCli, FixturePageShowsOnly3dLayouts) {
  const std::string page = (m_dir / "page.html").string();
  const poinsot::testing::Cli_run result =
      run("fixture analyse '" + std::string(POINSOT_DATA_DIR) + "/fixtures/plate-2d.json' --html '" + page + "'");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("--html shows 3D layouts"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(page));
}

}  // namespace
