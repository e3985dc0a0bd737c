#pragma once
// Independent references for the L-infinity GWS (docs/semantics.md section 10), for tests and
// benchmarks only: the Minkowski sum enumerated point by point (for Qhull), and the L-infinity Q_w
// linear program solved by GLPK's exact simplex.

#include <vector>

#include <Eigen/Core>

#include "testing/oracles/lp_oracle.hpp"

namespace gwsweep::oracle {

/// Every point of sum_i ({0} + W_i): one choice per contact (the origin or one of its wrenches),
/// (per_contact + 1)^contacts points; contact i owns wrenches [i * per_contact, (i + 1) *
/// per_contact). Small cases only (the caller keeps the count sensible).
std::vector<Eigen::VectorXd> minkowski_sum_points(const std::vector<Eigen::VectorXd>& wrenches,
                                                  int per_contact);

/// min t s.t. sum_ij lambda_ij w_ij = -disturbance, sum_j lambda_ij <= t for every contact i,
/// lambda >= 0: the least largest single-contact normal force that resists the disturbance.
/// `exact` finishes with GLPK's rational simplex (glp_exact), as lp_q_w does and for the same
/// reasons. value is +inf when infeasible, 0 for a zero disturbance.
LpResult lp_q_w_linf(const std::vector<Eigen::VectorXd>& wrenches, int per_contact,
                     const Eigen::VectorXd& disturbance, bool exact = true);

}  // namespace gwsweep::oracle
