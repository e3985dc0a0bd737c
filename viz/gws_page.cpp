#include "viz/gws_page.hpp"

#include <algorithm>

#include "viz/html_page.hpp"
#include "viz/json_writer.hpp"

namespace gwsweep::viz {
namespace {

void vec(JsonWriter& w, const Vec3& v) {
  w.begin_array().value(v[0]).value(v[1]).value(v[2]).end_array();
}

void scene_json(JsonWriter& w, const GwsScene& s) {
  w.begin_object();
  w.member("grasp", s.grasp).member("space", s.space).member("model", s.model);
  w.key("axes").begin_array();
  for (const GwsAxis& a : s.axes)
    w.begin_object()
        .member("name", a.name)
        .member("label", a.label)
        .member("toPhysical", a.to_physical)
        .member("physicalUnit", a.physical_unit)
        .end_object();
  w.end_array();
  w.key("fixed").begin_array();
  if (s.space == "slice")
    for (int j = 0; j < 3; ++j)
      w.begin_object().member("name", s.fixed_names[j]).member("value", s.slice_at[j]).end_object();
  w.end_array();
  w.member("torqueScale", s.frame.torque_scale);
  w.key("reference");
  vec(w, s.frame.reference);
  w.member("forceClosure", s.quality.force_closure).member("qEps", s.quality.q_eps);
  w.member("qEpsSigned", s.quality.q_eps_signed).member("nFacets", s.quality.n_facets);
  w.member("hullNote", s.hull_note).member("note", s.note);
  w.key("vertices").begin_array();
  for (const Vec3& v : s.vertices) vec(w, v);
  w.end_array();
  w.key("faces").begin_array();
  for (const GwsFace& f : s.faces) {
    w.begin_array();
    for (int v : f.loop) w.value(v);
    w.end_array();
  }
  w.end_array();
  w.key("triangles").begin_array();
  for (const auto& t : scene_triangles(s))
    w.begin_array().value(t[0]).value(t[1]).value(t[2]).end_array();
  w.end_array();
  w.key("disturbances").begin_array();
  for (const GwsDisturbance& d : s.disturbances) {
    w.begin_object().member("name", d.name).key("balancing");
    vec(w, d.balancing);
    w.member("qW", d.q_w).key("exit");
    if (d.exit)
      vec(w, *d.exit);
    else
      w.null();
    w.member("inside", d.inside).member("offSlice", d.off_slice).end_object();
  }
  w.end_array();
  w.key("contacts").begin_array();
  for (const Contact& c : s.contacts) {
    w.begin_object().key("point");
    vec(w, c.point);
    w.key("normal");
    vec(w, c.normal);
    w.member("mu", c.mu).end_object();
  }
  w.end_array();
  w.end_object();
}

constexpr const char* kStyle = R"CSS(
body { font-family: sans-serif; margin: 12px; color: #222; }
h1 { font-size: 18px; margin: 0 0 8px; }
#gws-panels { display: flex; flex-wrap: wrap; gap: 12px; }
.gws-panel { border: 1px solid #ccc; padding: 6px; }
.gws-panel h2 { font-size: 15px; margin: 2px 0; }
.gws-panel p { font-size: 12px; margin: 2px 0; }
.gws-views { display: flex; gap: 6px; }
canvas { display: block; }
#gws-tooltip { position: fixed; pointer-events: none; background: #fffbe6; border: 1px solid #aa8;
  padding: 3px 6px; font-size: 12px; display: none; white-space: pre; }
.gws-note { color: #a33; }
.gws-row-note { color: #555; max-width: 460px; }
)CSS";

}  // namespace

std::string gws_scene_json(std::span<const GwsScene> scenes, const GwsPageOptions& options) {
  double extent = 0;
  for (const GwsScene& s : scenes) extent = std::max(extent, scene_extent(s));
  JsonWriter w;
  w.begin_object().member("title", options.title).member("objectView", options.object_view);
  w.member("extent", extent > 0 ? extent : 1.0);
  w.key("grasps").begin_array();
  for (const GwsScene& s : scenes) scene_json(w, s);
  w.end_array().end_object();
  return w.text();
}

std::string gws_page(std::span<const GwsScene> scenes, const GwsPageOptions& options) {
  HtmlPage page;
  page.title = options.title;
  page.style = kStyle;
  page.body_html = "<h1>" + html_escape(options.title) +
                   "</h1>\n<p>Drag to rotate, scroll to zoom, hover over a point for its "
                   "values. Red: the balancing wrench -w of each disturbance, with the ray from "
                   "the origin to where it leaves the hull; green: the Q_eps ball.</p>\n"
                   "<div id=\"gws-panels\"></div><div id=\"gws-tooltip\"></div>";
  page.data_json = gws_scene_json(scenes, options);
  page.modules.assign(gws_view_modules().begin(), gws_view_modules().end());
  page.page_script = "src/gws_view.js";
  return html_page_text(page);
}

}  // namespace gwsweep::viz
