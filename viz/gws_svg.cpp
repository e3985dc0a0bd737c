#include "viz/gws_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "viz/html_page.hpp"
#include "viz/json_writer.hpp"

namespace gwsweep::viz {
namespace {

// Short numbers for labels (the page and the data carry the full ones).
std::string label_number(double v) {
  if (std::isinf(v)) return v > 0 ? "\u221e" : "-\u221e";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string px(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

// An orthographic camera: world (X right-ish, Y, Z up) to panel pixels, and depth.
struct Camera {
  Vec3 right, up, eye;
  double scale;  // pixels per wrench unit
  double cx, cy;
  std::array<int, 3> axes;  // scene coordinate index drawn as world X, Y, Z

  Vec3 world(const Vec3& p) const { return Vec3(p[axes[0]], p[axes[1]], p[axes[2]]); }
  double x(const Vec3& p) const { return cx + scale * world(p).dot(right); }
  double y(const Vec3& p) const { return cy - scale * world(p).dot(up); }
  double depth(const Vec3& p) const { return world(p).dot(eye); }  // larger: nearer
  std::string point(const Vec3& p) const { return px(x(p)) + "," + px(y(p)); }
};

Camera make_camera(const GwsScene& scene, const SvgView& view, double extent, double cx,
                   double cy) {
  const double az = view.azimuth_deg * std::numbers::pi / 180.0;
  const double el = view.elevation_deg * std::numbers::pi / 180.0;
  Camera c;
  c.eye = Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  c.right = Vec3(-std::sin(az), std::cos(az), 0.0);
  c.up = c.eye.cross(c.right);
  c.scale = 0.36 * view.panel_size / extent;
  c.cx = cx;
  c.cy = cy;
  c.axes = picture_axes(scene);
  return c;
}

void panel(std::string& out, const GwsScene& scene, const Camera& cam, double extent, double left,
           int size) {
  const auto line = [&](const Vec3& a, const Vec3& b, const std::string& cls,
                        const std::string& style) {
    out += "<line class=\"" + cls + "\" x1=\"" + px(cam.x(a)) + "\" y1=\"" + px(cam.y(a)) +
           "\" x2=\"" + px(cam.x(b)) + "\" y2=\"" + px(cam.y(b)) + "\" " + style + "/>\n";
  };
  const auto text = [&](double x, double y, const std::string& s, const std::string& style) {
    out += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" " + style + ">" + html_escape(s) +
           "</text>\n";
  };
  // Title: the grasp and its metrics.
  text(left + 10, 20, scene.grasp, "font-size=\"15\" font-weight=\"bold\"");
  text(left + 10, 38,
       std::string(scene.quality.force_closure ? "force closure" : "no force closure") +
           ", Q_eps = " + label_number(scene.quality.q_eps) + " N (" + scene.space + ", " +
           scene.model + ")",
       "font-size=\"11\"");
  if (!scene.note.empty()) text(left + 10, 53, scene.note, "font-size=\"10\" fill=\"#555\"");
  // Axes, behind everything.
  for (int j = 0; j < 3; ++j) {
    Vec3 a = Vec3::Zero(), b = Vec3::Zero();
    a[j] = -extent;
    b[j] = extent;
    line(a, b, "gws-axis", "stroke=\"#888\" stroke-width=\"1\"");
    Vec3 tip = Vec3::Zero();
    tip[j] = 1.08 * extent;
    text(cam.x(tip) - 10, cam.y(tip), scene.axes[j].label, "font-size=\"11\" fill=\"#444\"");
  }
  // Faces back to front (painter's order by the mean depth of their corners).
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t f = 0; f < scene.faces.size(); ++f) {
    double depth = 0;
    for (int v : scene.faces[f].loop) depth += cam.depth(scene.vertices[v]);
    order.push_back({depth / scene.faces[f].loop.size(), f});
  }
  std::sort(order.begin(), order.end());
  for (const auto& [depth, f] : order) {
    out += "<polygon class=\"gws-face\" points=\"";
    for (int v : scene.faces[f].loop) out += cam.point(scene.vertices[v]) + " ";
    out +=
        "\" fill=\"#4a7fc1\" fill-opacity=\"0.22\" stroke=\"#24518a\" stroke-width=\"0.8\" "
        "stroke-linejoin=\"round\"/>\n";
  }
  if (!scene.hull_note.empty())
    text(left + 10, size - 12, scene.hull_note, "font-size=\"11\" fill=\"#a33\"");
  // The Q_eps ball and the origin.
  const Vec3 origin = Vec3::Zero();
  if (scene.quality.q_eps > 0)
    out += "<circle class=\"gws-qeps\" cx=\"" + px(cam.x(origin)) + "\" cy=\"" + px(cam.y(origin)) +
           "\" r=\"" + px(cam.scale * scene.quality.q_eps) +
           "\" fill=\"none\" stroke=\"#2a9d4a\" stroke-dasharray=\"3,2\"/>\n";
  out += "<circle class=\"gws-origin\" cx=\"" + px(cam.x(origin)) + "\" cy=\"" + px(cam.y(origin)) +
         "\" r=\"2.5\" fill=\"#000\"/>\n";
  // Disturbances: the ray to the exit point, then on to the balancing wrench.
  for (const GwsDisturbance& d : scene.disturbances) {
    if (d.exit) {
      line(origin, *d.exit, "gws-ray", "stroke=\"#c62828\" stroke-width=\"1.5\"");
      line(*d.exit, d.balancing, "gws-ray-beyond",
           "stroke=\"#c62828\" stroke-width=\"1\" stroke-dasharray=\"4,3\"");
      out += "<circle class=\"gws-exit\" cx=\"" + px(cam.x(*d.exit)) + "\" cy=\"" +
             px(cam.y(*d.exit)) + "\" r=\"3.5\" fill=\"#fff\" stroke=\"#c62828\"/>\n";
    } else {
      line(origin, d.balancing, "gws-ray-beyond",
           "stroke=\"#c62828\" stroke-width=\"1\" stroke-dasharray=\"2,3\"");
    }
    out += "<circle class=\"gws-disturbance\" cx=\"" + px(cam.x(d.balancing)) + "\" cy=\"" +
           px(cam.y(d.balancing)) + "\" r=\"4.5\" fill=\"#d32f2f\"/>\n";
    text(cam.x(d.balancing) + 7, cam.y(d.balancing) - 6,
         d.name + ": Q_w = " +
             (std::isfinite(d.q_w) ? label_number(d.q_w) + " N" : "\u221e (not resisted)"),
         "font-size=\"11\" fill=\"#b71c1c\"");
  }
}

}  // namespace

std::array<int, 3> picture_axes(const GwsScene& scene) {
  for (int j = 0; j < 3; ++j)
    if (scene.axes[j].name == "fz") {
      std::array<int, 3> out{};
      for (int i = 0, k = 0; i < 3; ++i)
        if (i != j) out[k++] = i;
      out[2] = j;
      return out;
    }
  return {0, 1, 2};
}

std::string gws_svg(std::span<const GwsScene> scenes, const SvgView& view) {
  double extent = 0;
  for (const GwsScene& s : scenes) extent = std::max(extent, scene_extent(s));
  if (!(extent > 0)) extent = 1;
  const int size = view.panel_size;
  const int width = size * static_cast<int>(std::max<std::size_t>(1, scenes.size()));
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
         "\" height=\"" + std::to_string(size) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
         std::to_string(size) + "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const double left = static_cast<double>(i) * size;
    out += "<g class=\"gws-panel\" data-grasp=\"" + html_escape(scenes[i].grasp) + "\">\n";
    const Camera cam = make_camera(scenes[i], view, extent, left + size / 2.0, size * 0.55);
    panel(out, scenes[i], cam, extent, left, size);
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace gwsweep::viz
