#pragma once
// Internal to the oracles: the one way they solve a loaded GLPK problem (lp_oracle.cpp,
// minkowski_oracle.cpp), so both use the same solver settings.

#include <glpk.h>

#include "testing/oracles/lp_oracle.hpp"

namespace gwsweep::oracle {

/// Solves `lp` (a minimisation, rows and columns loaded) with GLPK's rational simplex from the
/// standard basis when `exact` (independent of the floating-point solver: a warm start from its
/// basis was seen to inherit false verdicts), else the scaled floating-point simplex; iterations
/// and time are bounded (the floating-point simplex was seen to cycle on degenerate LPs). Sets
/// result.glpk_status, and feasible and value (the optimum, +inf when there is none). Deletes lp.
void solve_and_delete(glp_prob* lp, bool exact, LpResult& result);

}  // namespace gwsweep::oracle
