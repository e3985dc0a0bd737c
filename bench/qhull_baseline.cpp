#include "bench/qhull_baseline.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace gwsweep::bench {

BaselineResult qhull_metrics(const double* points, int dim, int n, const std::string& options,
                             std::span<const double> directions, std::span<double> q_w,
                             std::vector<double>& scratch) {
  BaselineResult result;
  scratch.assign(points, points + static_cast<std::size_t>(dim) * n);
  static FILE* devnull = std::fopen("/dev/null", "w");
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, devnull);
  std::string command = "qhull " + options;
  const int exit_code =
      qh_new_qhull(qh, dim, n, scratch.data(), False, command.data(), nullptr, devnull);
  if (exit_code == 0) {
    result.ok = true;
    double min_distance = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets {
      ++result.n_facets;
      min_distance = std::min(min_distance, -facet->offset);
    }
    result.q_eps_signed = min_distance;
    const double eps = 1e-9;
    const std::size_t k = q_w.size();
    for (std::size_t j = 0; j < k; ++j) {
      const double* u = directions.data() + j * dim;
      double un = 0.0;
      for (int c = 0; c < dim; ++c) un += u[c] * u[c];
      un = std::sqrt(un);
      if (un == 0.0) {
        q_w[j] = 0.0;
        continue;
      }
      double t_in = 0.0, t_out = std::numeric_limits<double>::infinity();
      bool blocked = false;
      FORALLfacets {
        double s = 0.0;
        for (int c = 0; c < dim; ++c) s += facet->normal[c] * u[c];
        s /= un;
        const double t = -facet->offset / s;
        if (s > 1e-12)
          t_out = std::min(t_out, t);
        else if (s < -1e-12)
          t_in = std::max(t_in, t);
        else
          blocked |= facet->offset > eps;
      }
      q_w[j] = (blocked || t_out < t_in - eps || !(t_out > eps))
                   ? std::numeric_limits<double>::infinity()
                   : un / t_out;
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return result;
}

}  // namespace gwsweep::bench
