#include "engine/evaluation/marker_grasps.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/formats/input_error.hpp"

namespace gwsweep {

std::vector<MarkerGrasp> project_marker_grasps(const MarkerFile& markers,
                                               const GraspableSurface& surface, double mu) {
  if (!(std::isfinite(mu) && mu >= 0.0))
    throw std::invalid_argument("friction coefficient mu must be finite and >= 0");
  std::vector<MarkerGrasp> grasps;
  grasps.reserve(markers.grasps.size());
  for (const MarkerGraspRecord& record : markers.grasps) {
    MarkerGrasp grasp;
    grasp.name = record.grasp;
    grasp.contacts.reserve(record.markers.size());
    grasp.provenance.reserve(record.markers.size());
    for (const MarkerRecord& m : record.markers) {
      const auto hit = surface.project(m.marker);
      if (!hit)
        throw InputError(markers.path.string(), static_cast<int>(m.line), "mx",
                         "marker of finger '" + m.finger + "' in grasp '" + record.grasp +
                             "' is at the sphere centre: it has no projection");
      grasp.contacts.push_back(Contact{hit->point, hit->inward_normal, mu});
      grasp.provenance.push_back(
          ContactProvenance{m.finger, m.marker, hit->distance, hit->face, m.line});
    }
    grasps.push_back(std::move(grasp));
  }
  return grasps;
}

std::vector<MarkerGrasp> load_marker_grasps(const std::filesystem::path& path,
                                            const GraspableSurface& surface, double mu) {
  return project_marker_grasps(read_marker_csv(path), surface, mu);
}

}  // namespace gwsweep
