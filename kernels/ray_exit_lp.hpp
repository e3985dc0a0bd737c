#pragma once
// Q_w in the L-infinity norm as the small LP it is, with an exactness certificate
// (docs/kernel.md, "The L-infinity GWS"; used by kernels/minkowski_gws.cpp).
//
// The ray t u (u a unit vector) leaves S = sum_i conv({0} + W_i) at
//   t_S = max { s : sum_ij mu_ij w_ij = s u, sum_j mu_ij <= 1 for every contact i, mu >= 0 },
// and Q_w = |w| / t_S for u = -w / |w| (docs/semantics.md section 10: this is the LP
// min { t : sum lambda w = -w, sum_j lambda_ij <= t } with lambda = t mu, s = |w| / t).
// Rows: K wrench rows (right-hand side 0) and one row per contact (right-hand side 1); columns:
// k * m edges mu, the ray s, one slack per contact row. A dense revised simplex with an explicit
// basis inverse solves it in (K + k)^2 work per pivot; its storage grows to the largest grasp seen
// and is then reused (no allocation in steady state).
//
// Why the answer is exact whatever the simplex's rounding: it is never trusted, only checked.
// - Lower bound: the final primal mu (negative entries cut to 0, a contact whose sum exceeds 1
//   scaled back to 1) gives the point x = sum mu w of S. Its component s_lo = x . u along the ray,
//   with x off the ray by at most eps, puts s_lo u within eps of S: t_S >= s_lo to eps.
// - Upper bound: the final dual v (the wrench rows' prices, normalised to |v| = 1, v . u > 0) is a
//   plane v . x <= h(v) that holds all of S (h is S's support function, computed afresh from the
//   wrenches); the ray meets it at h(v) / (v . u), so t_S <= h(v) / (v . u).
// - Accepted when h(v) - s_lo (v . u) <= eps: the plane is within eps of the point s_lo u on the
//   ray. That is the hull route's test word for word (support_build.hpp: the exit facet, normal a
//   and depth d, is verified when h(a) <= d + eps, and t_P = d / (a . u)), so the result is exact
//   to the same eps, relative to the ray's angle with the plane.
// Anything else (no pivot for a wrench row, an iteration cap, a failed check) is `undecided`, and
// the caller answers that ray by the hull route instead. +inf is certified the same way: s_lo <=
// eps (the caller's q_w_from_exit turns an exit within eps into +inf) with v . w_ij <= 0 for
// every edge, up to eps.

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "kernels/simd_abi_check.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {

template <int K>
class RayExitLp {
 public:
  using Point = Eigen::Matrix<double, K, 1>;
  enum class Outcome { certified, undecided };

  /// The exit t_S of the ray t u (|u| = 1) from the sum of the contacts' sets; contact i owns
  /// wrenches [i * per, (i + 1) * per). `support(v)` must return h(v) of that sum. On certified,
  /// exit_t is t_S to eps (the file comment); on undecided, exit_t is untouched.
  template <class Support>
  Outcome solve(std::span<const Point> wrenches, int per, const Point& u, double eps,
                Support&& support, double& exit_t);

  /// Simplex pivots of the last solve (its crash pivots included), for tests and benchmarks.
  int last_pivots() const { return pivots_; }

 private:
  // Column ids: [0, n) the edges, n the ray, n + 1 + i contact i's slack, n + 1 + k + r the
  // artificial of wrench row r (only in the starting basis).
  int rows_ = 0, n_ = 0, contacts_ = 0;
  std::vector<double> binv_;     // rows_ x rows_, row-major: the basis inverse
  std::vector<double> x_;        // the basic variables' values
  std::vector<int> basic_;       // the column basic in each row
  std::vector<unsigned char> in_basis_;
  std::vector<double> alpha_;    // B^-1 times the entering column
  std::vector<double> column_;   // the entering column
  std::vector<double> scaled_;   // the wrenches divided by their largest coordinate, K per edge
  std::vector<double> mu_;       // the primal edges, for the lower bound
  int pivots_ = 0;

  void column(int j, const Point& u);
  void pivot(int row);
};

template <int K>
void RayExitLp<K>::column(int j, const Point& u) {
  std::fill(column_.begin(), column_.end(), 0.0);
  if (j < n_) {
    for (int r = 0; r < K; ++r) column_[r] = scaled_[j * K + r];
    column_[K + j / (n_ / contacts_)] = 1.0;
  } else if (j == n_) {
    for (int r = 0; r < K; ++r) column_[r] = -u[r];
  } else if (j < n_ + 1 + contacts_) {
    column_[K + (j - n_ - 1)] = 1.0;
  } else {
    column_[j - n_ - 1 - contacts_] = 1.0;
  }
}

// Exchanges the basic variable of `row` for the column in column_ (alpha_ = B^-1 column_).
template <int K>
void RayExitLp<K>::pivot(int row) {
  const int R = rows_;
  const double inv = 1.0 / alpha_[row];
  double* pr = &binv_[static_cast<std::size_t>(row) * R];
  for (int c = 0; c < R; ++c) pr[c] *= inv;
  x_[row] *= inv;
  for (int l = 0; l < R; ++l) {
    if (l == row || alpha_[l] == 0.0) continue;
    const double f = alpha_[l];
    double* pl = &binv_[static_cast<std::size_t>(l) * R];
    for (int c = 0; c < R; ++c) pl[c] -= f * pr[c];
    x_[l] -= f * x_[row];
  }
  ++pivots_;
}

template <int K>
template <class Support>
typename RayExitLp<K>::Outcome RayExitLp<K>::solve(std::span<const Point> wrenches, int per,
                                                   const Point& u, double eps, Support&& support,
                                                   double& exit_t) {
  pivots_ = 0;
  n_ = static_cast<int>(wrenches.size());
  contacts_ = n_ / per;
  if (contacts_ == 0) return Outcome::undecided;
  rows_ = K + contacts_;
  const int R = rows_;
  const int columns = n_ + 1 + contacts_ + K;

  // The wrench rows in units of the largest coordinate, so that the pivot tolerances are
  // relative; the ray's s then comes out in the same units (scaled back below).
  double unit = 0.0;
  for (const Point& w : wrenches) unit = std::max(unit, w.cwiseAbs().maxCoeff());
  if (!(unit > 0.0) || !std::isfinite(unit)) return Outcome::undecided;
  scaled_.resize(static_cast<std::size_t>(n_) * K);
  for (int j = 0; j < n_; ++j)
    for (int r = 0; r < K; ++r) scaled_[j * K + r] = wrenches[j][r] / unit;

  binv_.assign(static_cast<std::size_t>(R) * R, 0.0);
  for (int r = 0; r < R; ++r) binv_[static_cast<std::size_t>(r) * R + r] = 1.0;
  x_.assign(R, 0.0);
  basic_.resize(R);
  in_basis_.assign(columns, 0);
  alpha_.resize(R);
  column_.resize(R);
  for (int r = 0; r < K; ++r) basic_[r] = n_ + 1 + contacts_ + r;  // artificials, at 0
  for (int i = 0; i < contacts_; ++i) {
    basic_[K + i] = n_ + 1 + i;  // slacks, at 1
    x_[K + i] = 1.0;
  }
  for (int r = 0; r < R; ++r) in_basis_[basic_[r]] = 1;

  auto solve_alpha = [&] {
    for (int l = 0; l < R; ++l) {
      const double* pl = &binv_[static_cast<std::size_t>(l) * R];
      double a = 0.0;
      for (int c = 0; c < R; ++c) a += pl[c] * column_[c];
      alpha_[l] = a;
    }
  };
  constexpr double kPivotTol = 1e-9;

  // Crash: every artificial is at 0, so it leaves for any column with a nonzero entry in its row
  // without changing a value (the basis stays feasible). The largest entry, for stability.
  for (int r = 0; r < K; ++r) {
    const double* pr = &binv_[static_cast<std::size_t>(r) * R];
    int best = -1;
    double best_abs = kPivotTol;
    for (int j = 0; j <= n_; ++j) {
      if (in_basis_[j]) continue;
      double a;
      if (j < n_) {
        a = pr[K + j / per];
        for (int c = 0; c < K; ++c) a += pr[c] * scaled_[j * K + c];
      } else {
        a = 0.0;
        for (int c = 0; c < K; ++c) a -= pr[c] * u[c];
      }
      if (std::abs(a) > best_abs) {
        best_abs = std::abs(a);
        best = j;
      }
    }
    if (best < 0) return Outcome::undecided;  // the wrenches and the ray span fewer than K
    column(best, u);
    solve_alpha();
    in_basis_[basic_[r]] = 0;
    basic_[r] = best;
    in_basis_[best] = 1;
    pivot(r);
  }

  // Primal simplex, maximising s: the prices are the row of B^-1 where s is basic (its cost is
  // the only nonzero one), or 0 while it is not. Dantzig's rule, Bland's after a run of pivots
  // that do not move (the start is degenerate: every wrench row is at 0).
  constexpr double kPriceTol = 1e-11;
  const int max_pivots = 50 + 4 * columns;
  int stalled = 0;
  for (;;) {
    if (pivots_ > max_pivots) return Outcome::undecided;
    int s_row = -1;
    for (int l = 0; l < R; ++l)
      if (basic_[l] == n_) s_row = l;
    const double* pi = s_row >= 0 ? &binv_[static_cast<std::size_t>(s_row) * R] : nullptr;
    const bool bland = stalled > 2 * R;
    int enter = -1;
    double best = kPriceTol;
    for (int j = 0; j < n_ + 1 + contacts_; ++j) {
      if (in_basis_[j]) continue;
      double d;  // reduced cost c_j - pi . A_j
      if (j < n_) {
        d = 0.0;
        if (pi) {
          d = -pi[K + j / per];
          for (int c = 0; c < K; ++c) d -= pi[c] * scaled_[j * K + c];
        }
      } else if (j == n_) {
        d = 1.0;
        if (pi)
          for (int c = 0; c < K; ++c) d += pi[c] * u[c];
      } else {
        d = pi ? -pi[K + (j - n_ - 1)] : 0.0;
      }
      if (bland && d > kPriceTol) {  // Bland: the first improving column
        enter = j;
        break;
      }
      if (!bland && d > best) {  // Dantzig: the most improving one
        best = d;
        enter = j;
      }
    }
    if (enter < 0) break;  // optimal
    column(enter, u);
    solve_alpha();
    int leave = -1;
    double theta = 0.0, leave_alpha = 0.0;
    for (int l = 0; l < R; ++l) {
      if (!(alpha_[l] > kPivotTol)) continue;
      const double t = std::max(0.0, x_[l]) / alpha_[l];
      const bool better = leave < 0 || t < theta ||
                          (t == theta && (bland ? basic_[l] < basic_[leave] : alpha_[l] > leave_alpha));
      if (better) {
        leave = l;
        theta = t;
        leave_alpha = alpha_[l];
      }
    }
    if (leave < 0) return Outcome::undecided;  // unbounded: impossible for a bounded S
    stalled = theta > 0.0 ? 0 : stalled + 1;
    in_basis_[basic_[leave]] = 0;
    basic_[leave] = enter;
    in_basis_[enter] = 1;
    pivot(leave);
  }

  // The certificate (the file comment), in the input's units.
  int s_row = -1;
  mu_.assign(n_, 0.0);
  for (int l = 0; l < R; ++l) {
    if (basic_[l] == n_) s_row = l;
    if (basic_[l] < n_) mu_[basic_[l]] = std::max(0.0, x_[l]);
  }
  if (s_row < 0) return Outcome::undecided;
  Point x = Point::Zero();
  for (int i = 0; i < contacts_; ++i) {
    double sum = 0.0;
    for (int j = i * per; j < (i + 1) * per; ++j) sum += mu_[j];
    const double cap = sum > 1.0 ? 1.0 / sum : 1.0;
    for (int j = i * per; j < (i + 1) * per; ++j)
      if (mu_[j] > 0.0) x += (mu_[j] * cap) * wrenches[j];
  }
  const double s_lo = std::max(0.0, x.dot(u));
  if (!((x - s_lo * u).norm() <= eps)) return Outcome::undecided;
  const double* pi = &binv_[static_cast<std::size_t>(s_row) * R];
  Point v;
  for (int c = 0; c < K; ++c) v[c] = -pi[c];  // the wrench rows' prices, in scaled units
  const double v_norm = v.norm();
  if (!(v_norm > 0.0) || !std::isfinite(v_norm)) return Outcome::undecided;
  v /= v_norm;
  const double along = v.dot(u);
  if (!(along > tol::kParallel)) return Outcome::undecided;
  const double h = support(v);
  if (!(h - s_lo * along <= eps)) return Outcome::undecided;
  exit_t = s_lo;
  return Outcome::certified;
}

}  // namespace gwsweep
