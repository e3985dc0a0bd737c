#pragma once
// The Q_w linear program solved by GLPK: the definition of Q_w (docs/semantics.md 4), used as the
// oracle for the kernel's ray cast and as a benchmark baseline.

#include <vector>

#include <Eigen/Core>

namespace gwsweep::oracle {

struct LpResult {
  bool feasible = false;
  double value = 0.0;  ///< min sum(lambda); +inf when infeasible
  int glpk_status = 0;
};

/// min sum(lambda) s.t. sum_i lambda_i wrenches[i] = -disturbance, lambda >= 0.
/// `exact` (the default) finishes with GLPK's rational-arithmetic simplex (glp_exact). Why: on grasp wrench sets (massively degenerate LPs) GLPK's floating-point
/// simplex was seen to stop at a non-optimal vertex and report it as optimal (up to 50% above the
/// true minimum), to report feasible problems infeasible, and to fail outright
/// (tests/kernels/grasp_quality_oracle_test.cpp, seed 11, grasps 43 and 55).
LpResult lp_q_w(const std::vector<Eigen::VectorXd>& wrenches, const Eigen::VectorXd& disturbance,
                bool exact = true);

}  // namespace gwsweep::oracle
