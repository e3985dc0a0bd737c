#include "testing/oracles/lp_oracle.hpp"

#include "testing/oracles/glpk_solve.hpp"

#include <limits>

#include <Eigen/SVD>
#include <glpk.h>

namespace gwsweep::oracle {

namespace {
constexpr double kRowSlack = 1e-12;
constexpr double kRankTol = 1e-10;  // relative singular value below which a direction is absent
}  // namespace

LpResult lp_q_w(const std::vector<Eigen::VectorXd>& wrenches_in,
                const Eigen::VectorXd& disturbance_in, bool exact) {
  LpResult result;
  const int cols = static_cast<int>(wrenches_in.size());
  if (disturbance_in.norm() == 0.0) {
    result.feasible = true;
    return result;
  }
  if (cols == 0) {
    result.value = std::numeric_limits<double>::infinity();
    return result;
  }
  // Rows in an orthonormal basis of the wrenches' column space (SVD): a lower-dimensional cone
  // (two contacts never span torque about the line joining them) otherwise has dependent rows,
  // and a disturbance in its span is infeasible by rounding for the exact solver. A disturbance
  // off the span by more than kRankTol of the scale cannot be resisted.
  const int dim = static_cast<int>(disturbance_in.size());
  Eigen::MatrixXd m(dim, cols);
  for (int c = 0; c < cols; ++c) m.col(c) = wrenches_in[c];
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU);
  const double sigma_max = svd.singularValues()[0];
  int rank = 0;
  while (rank < svd.singularValues().size() && svd.singularValues()[rank] > kRankTol * sigma_max)
    ++rank;
  const Eigen::MatrixXd basis = svd.matrixU().leftCols(rank);
  const Eigen::VectorXd disturbance = basis.transpose() * disturbance_in;
  if ((disturbance_in - basis * disturbance).norm() >
      kRankTol * std::max(sigma_max, disturbance_in.norm())) {
    result.value = std::numeric_limits<double>::infinity();
    result.glpk_status = GLP_NOFEAS;
    return result;
  }
  std::vector<Eigen::VectorXd> wrenches(cols);
  for (int c = 0; c < cols; ++c) wrenches[c] = basis.transpose() * wrenches_in[c];
  const int rows = rank;
  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  glp_add_rows(lp, rows);
  // Each equality is relaxed by kRowSlack times the input's scale: the disturbance is rounded, so
  // one that lies on the cone's boundary, or in the span of a lower-dimensional cone, is otherwise
  // infeasible by ~1e-17 for the exact solver. The slack changes the optimum by O(slack).
  double scale = disturbance.cwiseAbs().maxCoeff();
  for (const auto& w : wrenches) scale = std::max(scale, w.cwiseAbs().maxCoeff());
  const double slack = kRowSlack * scale;
  for (int r = 0; r < rows; ++r)
    glp_set_row_bnds(lp, r + 1, GLP_DB, -disturbance[r] - slack, -disturbance[r] + slack);
  glp_add_cols(lp, cols);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int c = 0; c < cols; ++c) {
    glp_set_col_bnds(lp, c + 1, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp, c + 1, 1.0);
    for (int r = 0; r < rows; ++r) {
      if (wrenches[c][r] == 0.0) continue;
      ia.push_back(r + 1);
      ja.push_back(c + 1);
      ar.push_back(wrenches[c][r]);
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  solve_and_delete(lp, exact, result);
  return result;
}

void solve_and_delete(glp_prob* lp, bool exact, LpResult& result) {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.it_lim = 100000;
  parm.tm_lim = 20000;  // ms
  if (exact) {
    glp_std_basis(lp);
    glp_exact(lp, &parm);
  } else {
    glp_scale_prob(lp, GLP_SF_AUTO);
    glp_adv_basis(lp, 0);
    glp_simplex(lp, &parm);
  }
  result.glpk_status = glp_get_status(lp);
  if (result.glpk_status == GLP_OPT) {
    result.feasible = true;
    result.value = glp_get_obj_val(lp);
  } else {
    result.value = std::numeric_limits<double>::infinity();
  }
  glp_delete_prob(lp);
}

}  // namespace gwsweep::oracle
