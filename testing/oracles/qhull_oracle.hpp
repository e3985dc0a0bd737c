#pragma once
// Qhull (libqhull_r, the library GraspIt! uses) as an independent hull oracle for tests and
// benchmarks. Not linked into the product.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace gwsweep::oracle {

struct QhullResult {
  bool ok = false;  ///< false when Qhull reported an error (e.g. a flat initial simplex)
  int exit_code = 0;
  std::string error;  ///< Qhull's message when !ok
  int n_facets = 0;
  std::vector<Eigen::VectorXd> normals;  ///< unit outward normals
  std::vector<double> offsets;           ///< inside is normal . x + offset <= 0
};

/// Runs Qhull on `points` (all of the same dimension) with `options` (without the leading
/// "qhull": for example "" for Qhull's defaults with merged facets, "Qt" for triangulated output,
/// "Pp n Qx QJ C-0.0001" for GraspIt's options).
QhullResult qhull_hull(const std::vector<Eigen::VectorXd>& points, const std::string& options);

/// The same from a flat row-major array of n points of dimension dim (no copies of Eigen vectors:
/// what the benchmark baseline times). `scratch` is reused between calls.
QhullResult qhull_hull(const double* coords, int dim, int n, const std::string& options,
                       std::vector<double>& scratch, bool collect_planes = true);

/// Number of non-redundant half-spaces a.x + d <= 0 (rows [a, d]) about the origin, which must
/// be strictly inside all of them: Qhull's half-space intersection ("H0,...,0"), whose vertices
/// are the half-spaces that are facets of the intersection. -1 when Qhull fails.
int qhull_halfspace_facets(const std::vector<Eigen::VectorXd>& halfspaces);

/// min over facets of -offset (GraspIt's signed epsilon from Qhull's facets).
double qhull_q_eps_signed(const QhullResult& hull);

/// Q_w by ray cast over Qhull's facets (same formula as the kernel's, independent hull).
double qhull_q_w(const QhullResult& hull, const Eigen::VectorXd& disturbance, double eps);

}  // namespace gwsweep::oracle
