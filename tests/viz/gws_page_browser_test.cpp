// The interactive GWS page in headless Chromium: it opens offline without an error, draws a
// non-blank canvas per grasp (and per object view), and the vertices it put into WebGL are the
// scene's, which are the kernel's hull (tests/viz/gws_scene_test.cpp).
#include "viz/gws_page.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/formats/grasp_csv.hpp"
#include "tests/support/browser_check.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep::viz {
namespace {

using gwsweep::test::browser_errors;
using gwsweep::test::check_page_in_browser;

TEST(GwsPageBrowser, DrawsTheKernelsHullOfEachGraspOffline) {
  GWSWEEP_REQUIRE_BROWSER();
  testing_support::TempDir dir("gws_page");
  GraspEvalOptions o;
  o.frame.torque_scale = 40.0;
  o.space.kind = SpaceKind::slice;
  const std::vector<Disturbance> weight = {{"200g", Vec3(0, 0, -1.962), Vec3::Zero()}};
  std::vector<GwsScene> scenes;
  const auto path = std::filesystem::path(GWSWEEP_SOURCE_DIR) / "examples/grasps/tripod_sphere.csv";
  for (const GraspRecord& g : read_grasps_csv(path, 0.5))
    if (g.id != "antipodal_pair") scenes.push_back(make_gws_scene(g.id, g.contacts, o, weight));
  ASSERT_EQ(scenes.size(), 2u);
  GwsPageOptions page;
  page.object_view = true;
  std::ofstream(dir.path() / "gws.html") << gws_page(scenes, page);

  const auto result = check_page_in_browser(dir.path() / "gws.html", R"([
      {"kind": "count", "selector": "canvas.gws-canvas", "min": 2, "max": 2},
      {"kind": "count", "selector": "canvas.gws-object-canvas", "min": 2, "max": 2},
      {"kind": "canvas", "selector": ".gws-panel:nth-child(1) canvas.gws-canvas", "minPixels": 2000},
      {"kind": "canvas", "selector": ".gws-panel:nth-child(2) canvas.gws-canvas", "minPixels": 2000},
      {"kind": "canvas", "selector": ".gws-panel:nth-child(1) canvas.gws-object-canvas", "minPixels": 2000}
    ])",
                                            dir.path() / "gws.png");
  ASSERT_TRUE(result["ok"].boolean) << browser_errors(result);
  const auto& info = result["testInfo"];
  ASSERT_EQ(info["grasps"].size(), 2u);
  for (std::size_t g = 0; g < scenes.size(); ++g) {
    const auto& drawn = info["grasps"][g];
    const GwsScene& s = scenes[g];
    EXPECT_EQ(drawn["grasp"].as_string(), s.grasp);
    ASSERT_EQ(drawn["vertices"].size(), s.vertices.size());
    ASSERT_EQ(drawn["drawnVertices"].size(), s.vertices.size());
    EXPECT_EQ(drawn["triangles"].as_int64(), static_cast<std::int64_t>(scene_triangles(s).size()));
    for (std::size_t i = 0; i < s.vertices.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        // The data block carries the exact doubles; WebGL holds them as 32-bit floats.
        EXPECT_EQ(drawn["vertices"][i][c].as_double(), s.vertices[i][c]);
        EXPECT_NEAR(drawn["drawnVertices"][i][c].as_double(), s.vertices[i][c], 1e-7);
      }
  }
  // The equatorial tripod's ray has its exit point; the latitude-30 tripod's has none.
  EXPECT_FALSE(info["grasps"][0]["disturbances"][0]["exit"].is_null());
  EXPECT_TRUE(info["grasps"][1]["disturbances"][0]["exit"].is_null());
  std::cout << "page ready after " << result["readyMs"].as_double() << " ms\n";
}

}  // namespace
}  // namespace gwsweep::viz
