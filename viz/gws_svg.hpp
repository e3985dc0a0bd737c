#pragma once
// A static picture of GWS scenes for papers, written directly (no browser): one panel per grasp,
// side by side with one shared scale, each an orthographic view with the hull's faces as
// translucent polygons sorted back to front, the axes with their labels, the origin, the Q_eps
// ball (a circle: the outline of a sphere in any orthographic view), and per disturbance the
// balancing wrench (red), the ray from the origin and its exit point with Q_w.

#include <span>
#include <string>

#include "viz/gws_scene.hpp"

namespace gwsweep::viz {

struct SvgView {
  double azimuth_deg = -55.0;   ///< about the vertical axis
  double elevation_deg = 22.0;  ///< above the horizontal plane
  int panel_size = 440;         ///< pixels per panel (square)
};

/// The SVG document. Each face is one <polygon class="gws-face">, so a panel of scene s has
/// s.faces.size() of them.
std::string gws_svg(std::span<const GwsScene> scenes, const SvgView& view = {});

/// Which free axis the pictures draw upwards: fz when it is free (a weight acts along it),
/// else the third free coordinate. The other two follow in their order.
std::array<int, 3> picture_axes(const GwsScene& scene);

}  // namespace gwsweep::viz
