// The certified L-infinity ray LP (kernels/ray_exit_lp.hpp) against GLPK's exact simplex on the
// same LP, on random grasps and random rays; the certificate must refuse a wrong support function
// and rank-deficient input rather than answer; almost every ray must be certified (the hull
// fallback stays rare, so a broken simplex fails here instead of hiding behind it).

#include "kernels/ray_exit_lp.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "kernels/contact_models.hpp"
#include "kernels/tolerances.hpp"
#include "testing/oracles/minkowski_oracle.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep {
namespace {

using P6 = Eigen::Matrix<double, 6, 1>;
// Against GLPK as the kernel's oracle tests hold Q_w (tests/kernels/minkowski_gws_test.cpp): the
// oracle relaxes its equality rows by a relative slack and rotates them into the wrenches' span,
// which moves grazing rays' values by a few 1e-9 relative; the LP's own gap is about 1e-15.
constexpr double kRelTol = 1e-7;

const ContactModel kPcwf8{ContactModelKind::pcwf, 8, 0.0, SfcSampling::parametric};
const ContactModel kPcwf4{ContactModelKind::pcwf, 4, 0.0, SfcSampling::parametric};
const ContactModel kSfc{ContactModelKind::sfc, 8, 5.0, SfcSampling::parametric};

double sum_support(const std::vector<Wrench>& w, int per, const P6& v) {
  double h = 0.0;
  for (std::size_t i = 0; i < w.size(); i += per) {
    double best = 0.0;
    for (int j = 0; j < per; ++j) best = std::max(best, v.dot(w[i + j]));
    h += best;
  }
  return h;
}

double eps_of(const std::vector<Wrench>& w, int per) {
  double scale = 0.0;
  for (std::size_t i = 0; i < w.size(); i += per) {
    double largest = 0.0;
    for (int j = 0; j < per; ++j) largest = std::max(largest, w[i + j].norm());
    scale += largest;
  }
  return tol::kRelative * scale;
}

struct Counts {
  int certified = 0, undecided = 0, finite = 0, infinite = 0;
};

void check_grasps(const ContactModel& model, int min_contacts, int max_contacts, int grasps,
                  unsigned seed, Counts& counts) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> contacts(min_contacts, max_contacts);
  std::normal_distribution<double> g(0.0, 1.0);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  const int per = wrenches_per_contact(model);
  RayExitLp<6> lp;
  for (int n = 0; n < grasps; ++n) {
    const int k = contacts(rng);
    const auto grasp = k == 3 ? oracle::random_tripod(rng, 40, 0.5)
                              : oracle::random_sphere_grasp(rng, k, 40, 0.6);
    const auto w = oracle::grasp_wrenches(grasp, model, frame);
    const double eps = eps_of(w, per);
    const auto dyn = oracle::to_dynamic(w);
    for (int r = 0; r < 6; ++r) {
      // Rays: a mix inside the cone (minus a positive mix of the wrenches) and random ones.
      P6 u;
      if (r < 3) {
        u.setZero();
        for (const Wrench& x : w) u += std::abs(g(rng)) * x;
      } else {
        for (int c = 0; c < 6; ++c) u[c] = g(rng);
      }
      u.normalize();
      double t = -1.0;
      const auto outcome = lp.solve(
          std::span<const P6>(w), per, u, eps, [&](const P6& v) { return sum_support(w, per, v); },
          t);
      const oracle::LpResult ref = oracle::lp_q_w_linf(dyn, per, -u);  // Q_w of w = -u
      if (outcome != RayExitLp<6>::Outcome::certified) {
        ++counts.undecided;
        continue;
      }
      ++counts.certified;
      SCOPED_TRACE(::testing::Message() << "grasp " << n << " ray " << r);
      if (std::isinf(ref.value)) {
        EXPECT_LE(t, eps);  // the caller turns an exit within eps into +inf
        ++counts.infinite;
      } else {
        ASSERT_GT(t, 0.0);
        EXPECT_NEAR(1.0 / t, ref.value, kRelTol * std::max(1.0, ref.value));
        ++counts.finite;
      }
    }
  }
}

TEST(RayExitLp, MatchesGlpkOnRandomGraspsAndRays) {
  Counts c;
  check_grasps(kPcwf8, 3, 4, 30, 11, c);
  check_grasps(kPcwf4, 3, 6, 30, 12, c);
  check_grasps(kSfc, 3, 3, 15, 13, c);
  std::printf("certified %d (finite %d, +inf %d), undecided %d\n", c.certified, c.finite,
              c.infinite, c.undecided);
  EXPECT_GT(c.finite, 200);
  EXPECT_GT(c.infinite, 10);
  EXPECT_LE(c.undecided * 50, c.certified);  // the hull fallback stays rare
}

// A support function that claims S is larger than it is: the dual plane then never meets the
// primal point within eps, and the solve must refuse rather than answer.
TEST(RayExitLp, RefusesWhenTheCertificateFails) {
  std::mt19937_64 rng(3);
  const TorqueFrame frame{Vec3(0, 0, -10), 50};
  const auto w = oracle::grasp_wrenches(oracle::random_tripod(rng, 40, 0.5), kPcwf8, frame);
  P6 u = P6::Zero();
  for (const Wrench& x : w) u += x;
  u.normalize();
  RayExitLp<6> lp;
  double t = -1.0;
  const double eps = eps_of(w, 8);
  auto honest = [&](const P6& v) { return sum_support(w, 8, v); };
  ASSERT_EQ(lp.solve(std::span<const P6>(w), 8, u, eps, honest, t),
            RayExitLp<6>::Outcome::certified);
  t = -1.0;
  auto inflated = [&](const P6& v) { return sum_support(w, 8, v) + 1e-6; };
  EXPECT_EQ(lp.solve(std::span<const P6>(w), 8, u, eps, inflated, t),
            RayExitLp<6>::Outcome::undecided);
  EXPECT_EQ(t, -1.0);
}

// Two contacts span only 5 dimensions of wrench space: no basis covers every wrench row, so the
// solve declines (the kernel answers such grasps in their span's coordinates instead).
TEST(RayExitLp, DeclinesWrenchesThatDoNotSpanTheSpace) {
  const TorqueFrame frame{Vec3::Zero(), 40.0};
  const std::vector<Contact> pair = {{Vec3(40, 0, 0), Vec3(-1, 0, 0), 0.5},
                                     {Vec3(-40, 0, 0), Vec3(1, 0, 0), 0.5}};
  const auto w = oracle::grasp_wrenches(pair, kPcwf8, frame);
  P6 u = -P6::Unit(2);
  RayExitLp<6> lp;
  double t = -1.0;
  EXPECT_EQ(lp.solve(
                std::span<const P6>(w), 8, u, eps_of(w, 8),
                [&](const P6& v) { return sum_support(w, 8, v); }, t),
            RayExitLp<6>::Outcome::undecided);
}

}  // namespace
}  // namespace gwsweep
