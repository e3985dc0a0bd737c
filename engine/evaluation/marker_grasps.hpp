#pragma once
// From recorded markers to grasps: each marker is projected onto the object's surface
// (docs/semantics.md section 7), giving a contact, and the projection is kept for reporting.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/geometry/graspable_surface.hpp"
#include "engine/formats/marker_csv.hpp"
#include "kernels/contact_models.hpp"

namespace gwsweep {

/// Where a contact came from, for printing beside the grasp's metrics.
struct ContactProvenance {
  std::string finger;
  Vec3 marker = Vec3::Zero();    ///< recorded marker, mm
  double marker_distance = 0.0;  ///< |marker - contact point|, mm
  int face = kNoFace;            ///< mesh triangle hit, kNoFace for a sphere
  long line = 0;                 ///< line of the marker in the marker file
};

/// One grasp: contacts[i] (projected point, unit inward normal, mu) and provenance[i] for the
/// same marker, in file order; pass `contacts` straight to GraspEvaluator::evaluate.
struct MarkerGrasp {
  std::string name;
  std::vector<Contact> contacts;
  std::vector<ContactProvenance> provenance;
};

/// Projects every marker of `markers` onto `surface`, with friction coefficient `mu` on every
/// contact. Throws std::invalid_argument when mu is negative or not finite (a caller bug), and
/// InputError (engine/formats/input_error.hpp) `MARKERS:LINE: field 'mx': ...` naming the marker's line
/// when a marker cannot be projected (at a sphere's centre).
std::vector<MarkerGrasp> project_marker_grasps(const MarkerFile& markers,
                                               const GraspableSurface& surface, double mu);

/// read_marker_csv(path) then project_marker_grasps; throws as both do.
std::vector<MarkerGrasp> load_marker_grasps(const std::filesystem::path& path,
                                            const GraspableSurface& surface, double mu);

}  // namespace gwsweep
