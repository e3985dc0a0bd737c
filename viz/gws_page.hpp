#pragma once
// The interactive GWS page: scenes (viz/gws_scene.hpp) as the page's JSON data, drawn by
// web/src/gws_view.js with three.js (rotate, zoom, hover for values), one panel per grasp with
// one shared scale, optionally with the object view (contacts and friction cones) beside each.

#include <span>
#include <string>

#include "viz/gws_scene.hpp"

namespace gwsweep::viz {

struct GwsPageOptions {
  std::string title = "gwsweep: grasp wrench space";
  bool object_view = false;
};

/// The scenes as the page's data block (the members gws_view.js reads; docs/visualisation.md).
std::string gws_scene_json(std::span<const GwsScene> scenes, const GwsPageOptions& options);

/// The whole self-contained page.
std::string gws_page(std::span<const GwsScene> scenes, const GwsPageOptions& options);

}  // namespace gwsweep::viz
