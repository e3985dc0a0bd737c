#include "testing/oracles/minkowski_oracle.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/SVD>
#include <glpk.h>

#include "testing/oracles/glpk_solve.hpp"

namespace gwsweep::oracle {

std::vector<Eigen::VectorXd> minkowski_sum_points(const std::vector<Eigen::VectorXd>& wrenches,
                                                  int per_contact) {
  const int contacts = static_cast<int>(wrenches.size()) / per_contact;
  const int dim = wrenches.empty() ? 0 : static_cast<int>(wrenches[0].size());
  std::vector<Eigen::VectorXd> sums{Eigen::VectorXd::Zero(dim)};
  for (int i = 0; i < contacts; ++i) {
    std::vector<Eigen::VectorXd> next;
    next.reserve(sums.size() * (per_contact + 1));
    for (const Eigen::VectorXd& s : sums) {
      next.push_back(s);  // this contact pushes with zero force
      for (int j = 0; j < per_contact; ++j) next.push_back(s + wrenches[i * per_contact + j]);
    }
    sums.swap(next);
  }
  return sums;
}

namespace {
constexpr double kRowSlack = 1e-12;  // as lp_q_w: the rounded disturbance may sit on the boundary
constexpr double kRankTol = 1e-10;   // relative singular value below which a direction is absent
}  // namespace

LpResult lp_q_w_linf(const std::vector<Eigen::VectorXd>& wrenches_in, int per_contact,
                     const Eigen::VectorXd& disturbance_in, bool exact) {
  LpResult result;
  const int n = static_cast<int>(wrenches_in.size());
  if (disturbance_in.norm() == 0.0) {
    result.feasible = true;
    return result;
  }
  result.value = std::numeric_limits<double>::infinity();
  if (n == 0) return result;
  // Equality rows in an orthonormal basis of the wrenches' span (SVD), as lp_q_w: dependent rows
  // make a disturbance in a lower-dimensional span infeasible by rounding for the exact solver.
  const int dim = static_cast<int>(disturbance_in.size());
  Eigen::MatrixXd m(dim, n);
  for (int c = 0; c < n; ++c) m.col(c) = wrenches_in[c];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU);
  const double sigma_max = svd.singularValues()[0];
  int rank = 0;
  while (rank < svd.singularValues().size() && svd.singularValues()[rank] > kRankTol * sigma_max)
    ++rank;
  const Eigen::MatrixXd basis = svd.matrixU().leftCols(rank);
  const Eigen::VectorXd disturbance = basis.transpose() * disturbance_in;
  if ((disturbance_in - basis * disturbance).norm() >
      kRankTol * std::max(sigma_max, disturbance_in.norm())) {
    result.glpk_status = GLP_NOFEAS;
    return result;
  }
  const int contacts = n / per_contact;
  double scale = disturbance.cwiseAbs().maxCoeff();
  std::vector<Eigen::VectorXd> w(n);
  for (int c = 0; c < n; ++c) {
    w[c] = basis.transpose() * wrenches_in[c];
    scale = std::max(scale, w[c].cwiseAbs().maxCoeff());
  }
  const double slack = kRowSlack * scale;

  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  // Rows: rank equalities (relaxed by the slack), then one row per contact: sum_j lambda_ij - t <= 0.
  glp_add_rows(lp, rank + contacts);
  for (int r = 0; r < rank; ++r)
    glp_set_row_bnds(lp, r + 1, GLP_DB, -disturbance[r] - slack, -disturbance[r] + slack);
  for (int i = 0; i < contacts; ++i) glp_set_row_bnds(lp, rank + i + 1, GLP_UP, 0.0, 0.0);
  // Columns: the lambdas, then t (the only one in the objective).
  glp_add_cols(lp, n + 1);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  auto put = [&](int row, int col, double v) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(v);
  };
  for (int c = 0; c < n; ++c) {
    glp_set_col_bnds(lp, c + 1, GLP_LO, 0.0, 0.0);
    for (int r = 0; r < rank; ++r)
      if (w[c][r] != 0.0) put(r + 1, c + 1, w[c][r]);
    put(rank + c / per_contact + 1, c + 1, 1.0);
  }
  glp_set_col_bnds(lp, n + 1, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(lp, n + 1, 1.0);
  for (int i = 0; i < contacts; ++i) put(rank + i + 1, n + 1, -1.0);
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

  solve_and_delete(lp, exact, result);  // value +inf without an optimum, as set above
  return result;
}

}  // namespace gwsweep::oracle
