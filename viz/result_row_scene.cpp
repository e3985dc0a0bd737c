#include "viz/result_row_scene.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "viz/json_writer.hpp"

namespace gwsweep::viz {
namespace {

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return shortest_number(v);
}

bool same_space(const Space& a, const Space& b) {
  if (a.kind != b.kind) return false;
  if (a.kind == SpaceKind::full6d) return true;
  if (a.free != b.free) return false;
  return a.kind == SpaceKind::projection || a.fixed_values == b.fixed_values;
}

// Bit for bit: the drawn number is the stored one, not merely close to it.
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

std::string result_row_name(const ResultRowGrasp& row) {
  std::string name = "sample " + std::to_string(row.sample);
  if (row.trial) {
    name += " (trial " + *row.trial;
    if (row.replicate) name += ", replicate " + std::to_string(*row.replicate);
    name += ")";
  }
  return name + ", grid point " + std::to_string(row.grid_point);
}

Space default_drawn_space(const GraspEvalOptions& recorded) {
  if (recorded.space.kind != SpaceKind::full6d) return recorded.space;
  Space slice;  // free fz, tx, ty; fixed fx = fy = tz = 0
  slice.kind = SpaceKind::slice;
  return slice;
}

GwsScene result_row_scene(const ResultRowGrasp& row, const std::string& title,
                          const std::optional<Space>& drawn_space) {
  if (row.status != "ok")
    throw std::invalid_argument(result_row_name(row) + " has status '" + row.status +
                                "': its markers did not project onto the object, so it has no "
                                "grasp to draw");
  GraspEvalOptions options = row.options;
  options.norm = GwsNorm::l1;  // pictures are of the L1 GWS
  if (drawn_space) options.space = *drawn_space;
  if (options.space.kind == SpaceKind::full6d)
    throw std::invalid_argument(
        "the rows were evaluated in 6d space, which cannot be drawn: a picture shows a 3-D "
        "space (slice or projection)");
  GwsScene scene = make_gws_scene(title, row.contacts, options, row.disturbances);

  // The picture is the L1 GWS; an L-infinity study's values belong to another body (the
  // Minkowski sum), so they are listed beside it rather than compared with it.
  if (row.options.norm == GwsNorm::linf) {
    std::string note = std::string("drawn: the L1 GWS in ") + scene.space +
                       " space; the file's values are of the L-infinity norm: q_eps_linf = " +
                       number_text(row.q_eps);
    for (std::size_t k = 0; k < row.disturbances.size(); ++k)
      note += ", q_w_linf_" + row.disturbances[k].name + " = " + number_text(row.q_w[k]);
    scene.note = note;
    return scene;
  }
  if (!same_space(options.space, row.options.space)) {
    std::string note = std::string("drawn in ") + scene.space + " space; the file's (" +
                       space_kind_name(row.options.space.kind) +
                       ") values: q_eps = " + number_text(row.q_eps);
    for (std::size_t k = 0; k < row.disturbances.size(); ++k)
      note += ", q_w_" + row.disturbances[k].name + " = " + number_text(row.q_w[k]);
    scene.note = note;
    return scene;
  }
  std::string differ;
  const auto compare = [&](const std::string& name, double drawn, double stored) {
    if (same_bits(drawn, stored)) return;
    differ += (differ.empty() ? "" : ", ") + name + " drawn " + number_text(drawn) + ", stored " +
              number_text(stored);
  };
  compare("q_eps", scene.quality.q_eps, row.q_eps);
  for (std::size_t k = 0; k < scene.disturbances.size(); ++k)
    compare("q_w_" + row.disturbances[k].name, scene.disturbances[k].q_w, row.q_w[k]);
  scene.note = differ.empty() ? "Q_eps and every Q_w equal the values stored in the file"
                              : "differs from the file (another gwsweep build?): " + differ;
  return scene;
}

}  // namespace gwsweep::viz
