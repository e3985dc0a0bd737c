// `gwsweep plot gws` end to end: the HTML page and the SVG of the bundled grasps, and each bad
// input refused with one clear line and nothing written.
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"

namespace gwsweep::cli_test {
namespace {

const std::string kGrasps = std::string(GWSWEEP_SOURCE_DIR) + "/examples/grasps/tripod_sphere.csv";
const std::string kObject =
    std::string(GWSWEEP_SOURCE_DIR) + "/examples/objects/reference_apparatus.toml";
const std::string kTrials = std::string(GWSWEEP_SOURCE_DIR) + "/examples/trials/tiny_trials.csv";

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

class PlotCli : public TempDirTest {
 protected:
  // The failure contract: exit status, one stderr line matching, no output file left.
  void expect_failure(const std::string& args, int status, const std::string& message_regex) {
    const fs::path html = dir_ / "out.html";
    const fs::path svg = dir_ / "out.svg";
    const Result r = run_gwsweep(
        "plot gws " + args + " --out " + quoted(html.string()) + " --svg " + quoted(svg.string()),
        dir_);
    EXPECT_EQ(r.status, status) << r.err;
    const std::vector<std::string> lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_TRUE(std::regex_match(lines[0], std::regex("gwsweep: error: " + message_regex)))
        << lines[0];
    EXPECT_FALSE(fs::exists(html));
    EXPECT_FALSE(fs::exists(svg));
  }
};

TEST_F(PlotCli, WritesThePageAndTheSvgOfChosenGrasps) {
  const fs::path html = dir_ / "two.html";
  const fs::path svg = dir_ / "two.svg";
  const Result r = run_gwsweep("plot gws " + quoted(kGrasps) +
                                   " --torque-scale 40 --disturbance 0,0,-1.962,0,0,0"
                                   " --grasp equator_tripod,lat30_tripod --object-view --out " +
                                   quoted(html.string()) + " --svg " + quoted(svg.string()),
                               dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string page = file_bytes(html);
  EXPECT_NE(page.find("\"grasp\":\"equator_tripod\""), std::string::npos);
  EXPECT_NE(page.find("\"grasp\":\"lat30_tripod\""), std::string::npos);
  EXPECT_EQ(page.find("\"grasp\":\"antipodal_pair\""), std::string::npos);
  EXPECT_NE(page.find("\"objectView\":true"), std::string::npos);
  EXPECT_NE(page.find("\"qW\":3.924000000000003"), std::string::npos);  // eval's digits
  EXPECT_NE(page.find("\"qW\":\"inf\""), std::string::npos);
  const std::string picture = file_bytes(svg);
  EXPECT_EQ(count(picture, "<g class=\"gws-panel\""), 2u);
  EXPECT_GT(count(picture, "<polygon class=\"gws-face\""), 20u);
  EXPECT_EQ(count(picture, "<circle class=\"gws-exit\""), 1u);
}

TEST_F(PlotCli, MarkersOfAnObjectAsEvalTakesThem) {
  const fs::path svg = dir_ / "trials.svg";
  const Result r =
      run_gwsweep("plot gws --object " + quoted(kObject) + " --trials " + quoted(kTrials) +
                      " --model sfc --torsion-length 3.2 --space projection"
                      " --disturbance D1 --grasp S01_01 --svg " +
                      quoted(svg.string()),
                  dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count(file_bytes(svg), "<g class=\"gws-panel\""), 1u);
}

TEST_F(PlotCli, SixDimensionalSpaceIsAUsageError) {
  expect_failure(quoted(kGrasps) + " --torque-scale 40 --space 6d", kExitUsage,
                 "--space 6d cannot be drawn: a picture shows a 3-D space; .*");
}

TEST_F(PlotCli, UnknownGraspIdIsNamedWithTheFile) {
  expect_failure(quoted(kGrasps) + " --torque-scale 40 --grasp equator_tripod,nope", kExitUsage,
                 "--grasp: no grasp 'nope' in " + literal(kGrasps) +
                     " \\(it has 3: equator_tripod, lat30_tripod, antipodal_pair\\)");
}

TEST_F(PlotCli, MissingFileIsNamed) {
  expect_failure(quoted((dir_ / "missing.csv").string()) + " --torque-scale 40", kExitInputData,
                 ".*missing\\.csv: cannot open grasps file: .*");
}

TEST_F(PlotCli, EvalsChecksApply) {
  expect_failure(quoted(kGrasps), kExitUsage, "--torque-scale is required: .*");
  expect_failure(quoted(kGrasps) + " --torque-scale 40 --edges 4 --model sfc", kExitUsage,
                 "--edges applies only to --model pcwf");
}

TEST_F(PlotCli, NothingToWriteIsAUsageError) {
  const Result r = run_gwsweep("plot gws " + quoted(kGrasps) + " --torque-scale 40", dir_);
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("nothing to write: give --out FILE.html and/or --svg FILE.svg"),
            std::string::npos);
}

}  // namespace
}  // namespace gwsweep::cli_test
