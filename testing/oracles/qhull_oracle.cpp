#include "testing/oracles/qhull_oracle.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace gwsweep::oracle {

QhullResult qhull_hull(const double* coords, int dim, int n, const std::string& options,
                       std::vector<double>& scratch, bool collect_planes) {
  QhullResult result;
  scratch.assign(coords, coords + static_cast<std::size_t>(dim) * n);
  char* err_buffer = nullptr;
  std::size_t err_size = 0;
  FILE* err = open_memstream(&err_buffer, &err_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  std::string command = "qhull " + options;
  result.exit_code = qh_new_qhull(qh, dim, n, scratch.data(), False, command.data(), nullptr, err);
  if (result.exit_code == 0) {
    result.ok = true;
    facetT* facet;
    FORALLfacets {
      ++result.n_facets;
      if (!collect_planes) continue;
      Eigen::VectorXd a(dim);
      for (int k = 0; k < dim; ++k) a[k] = facet->normal[k];
      result.normals.push_back(a);
      result.offsets.push_back(facet->offset);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(err);
  if (!result.ok && err_buffer) result.error = err_buffer;
  std::free(err_buffer);
  return result;
}

QhullResult qhull_hull(const std::vector<Eigen::VectorXd>& points, const std::string& options) {
  if (points.empty()) return {};
  const int dim = static_cast<int>(points[0].size());
  std::vector<double> flat;
  for (const auto& p : points) flat.insert(flat.end(), p.data(), p.data() + dim);
  std::vector<double> scratch;
  return qhull_hull(flat.data(), dim, static_cast<int>(points.size()), options, scratch);
}

int qhull_halfspace_facets(const std::vector<Eigen::VectorXd>& halfspaces) {
  if (halfspaces.empty()) return -1;
  const int cols = static_cast<int>(halfspaces[0].size());
  std::vector<double> flat;
  for (const auto& h : halfspaces) flat.insert(flat.end(), h.data(), h.data() + cols);
  std::string command = "qhull H";
  for (int c = 0; c + 1 < cols; ++c) command += c == 0 ? "0" : ",0";
  FILE* devnull = std::fopen("/dev/null", "w");
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, devnull);
  const int exit_code = qh_new_qhull(qh, cols, static_cast<int>(halfspaces.size()), flat.data(),
                                     False, command.data(), nullptr, devnull);
  const int count = exit_code == 0 ? qh->num_vertices : -1;
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(devnull);
  return count;
}

double qhull_q_eps_signed(const QhullResult& hull) {
  double m = std::numeric_limits<double>::infinity();
  for (double d : hull.offsets) m = std::min(m, -d);
  return m;
}

double qhull_q_w(const QhullResult& hull, const Eigen::VectorXd& disturbance, double eps) {
  const Eigen::VectorXd u = -disturbance;
  const double un = u.norm();
  if (un == 0.0) return 0.0;
  double t_in = 0.0, t_out = std::numeric_limits<double>::infinity();
  bool blocked = false;
  for (std::size_t f = 0; f < hull.offsets.size(); ++f) {
    const double s = hull.normals[f].dot(u) / un;
    const double t = -hull.offsets[f] / s;
    if (s > 1e-12)
      t_out = std::min(t_out, t);
    else if (s < -1e-12)
      t_in = std::max(t_in, t);
    else
      blocked |= hull.offsets[f] > eps;
  }
  if (blocked || t_out < t_in - eps || !(t_out > eps))
    return std::numeric_limits<double>::infinity();
  return un / t_out;
}

}  // namespace gwsweep::oracle
