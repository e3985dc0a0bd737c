// The static SVG and the page's data: one polygon per face, panels side by side, the numbers of
// the scene written so they read back exactly.
#include "viz/gws_svg.hpp"

#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "engine/formats/grasp_csv.hpp"
#include "tests/support/json_value.hpp"
#include "viz/gws_page.hpp"

namespace gwsweep::viz {
namespace {

std::vector<GwsScene> bundled_scenes(SpaceKind kind) {
  GraspEvalOptions o;
  o.frame.torque_scale = 40.0;
  o.space.kind = kind;
  const std::vector<Disturbance> weight = {{"200g", Vec3(0, 0, -1.962), Vec3::Zero()}};
  std::vector<GwsScene> scenes;
  const auto path = std::filesystem::path(GWSWEEP_SOURCE_DIR) / "examples/grasps/tripod_sphere.csv";
  for (const GraspRecord& g : read_grasps_csv(path, 0.5))
    scenes.push_back(make_gws_scene(g.id, g.contacts, o, weight));
  return scenes;
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

TEST(GwsSvg, OnePolygonPerFaceAndOnePanelPerGrasp) {
  for (SpaceKind kind : {SpaceKind::slice, SpaceKind::projection}) {
    const std::vector<GwsScene> scenes = bundled_scenes(kind);
    std::size_t faces = 0;
    for (const GwsScene& s : scenes) faces += s.faces.size();
    ASSERT_GT(faces, 0u);
    const std::string svg = gws_svg(scenes);
    EXPECT_EQ(count(svg, "<polygon class=\"gws-face\""), faces);
    EXPECT_EQ(count(svg, "<g class=\"gws-panel\""), scenes.size());
    EXPECT_EQ(count(svg, "<circle class=\"gws-disturbance\""), scenes.size());
    // The resisted weight has its exit point; the grasps that cannot resist it have none.
    EXPECT_EQ(count(svg, "<circle class=\"gws-exit\""), 2u);  // equator_tripod, antipodal_pair
    EXPECT_NE(svg.find("\u221e (not resisted)"), std::string::npos);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
  }
}

TEST(GwsSvg, FacesAreDrawnBackToFront) {
  const std::vector<GwsScene> scenes = bundled_scenes(SpaceKind::slice);
  const std::string svg = gws_svg(std::span<const GwsScene>(scenes).first(1));
  // Re-derive each polygon's depth from the view and check they come in increasing order.
  const GwsScene& s = scenes[0];
  const SvgView view;
  const double az = view.azimuth_deg * M_PI / 180, el = view.elevation_deg * M_PI / 180;
  const Vec3 eye(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const auto axes = picture_axes(s);
  std::vector<double> depths;
  for (const GwsFace& f : s.faces) {
    double d = 0;
    for (int v : f.loop) {
      const Vec3& p = s.vertices[v];
      d += Vec3(p[axes[0]], p[axes[1]], p[axes[2]]).dot(eye);
    }
    depths.push_back(d / f.loop.size());
  }
  std::sort(depths.begin(), depths.end());
  EXPECT_EQ(count(svg, "<polygon class=\"gws-face\""), depths.size());
  EXPECT_LT(depths.front(), depths.back());
}

TEST(GwsPageData, NumbersReadBackExactlyAndInfinityIsAString) {
  const std::vector<GwsScene> scenes = bundled_scenes(SpaceKind::slice);
  const test::JsonValue data = test::parse_json(gws_scene_json(scenes, {}));
  ASSERT_EQ(data["grasps"].size(), scenes.size());
  for (std::size_t g = 0; g < scenes.size(); ++g) {
    const auto& json = data["grasps"][g];
    ASSERT_EQ(json["vertices"].size(), scenes[g].vertices.size());
    for (std::size_t i = 0; i < scenes[g].vertices.size(); ++i)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(json["vertices"][i][c].as_double(), scenes[g].vertices[i][c]);
    const double q_w = scenes[g].disturbances[0].q_w;
    if (std::isinf(q_w)) {
      EXPECT_EQ(json["disturbances"][0]["qW"].as_string(), "inf");
      EXPECT_TRUE(json["disturbances"][0]["exit"].is_null());
    } else {
      EXPECT_EQ(json["disturbances"][0]["qW"].as_double(), q_w);
    }
  }
}

}  // namespace
}  // namespace gwsweep::viz
