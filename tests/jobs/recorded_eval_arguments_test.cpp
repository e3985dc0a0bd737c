// parse_recorded_eval_arguments reads back what eval_arguments (jobs/study_provenance.hpp)
// records in gwsweep.eval_arguments: every setting bit for bit, and nothing it does not write.
#include "jobs/recorded_eval_arguments.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "jobs/study_provenance.hpp"

namespace gwsweep {
namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expect_same(const GraspEvalOptions& a, const GraspEvalOptions& b) {
  EXPECT_EQ(a.model.kind, b.model.kind);
  if (a.model.kind == ContactModelKind::pcwf) EXPECT_EQ(a.model.edges, b.model.edges);
  if (a.model.kind == ContactModelKind::sfc) {
    EXPECT_TRUE(same_bits(a.model.torsion_length, b.model.torsion_length));
    EXPECT_EQ(a.model.sampling, b.model.sampling);
  }
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(same_bits(a.frame.reference[k], b.frame.reference[k]));
  EXPECT_TRUE(same_bits(a.frame.torque_scale, b.frame.torque_scale));
  EXPECT_EQ(a.space.kind, b.space.kind);
  if (a.space.kind != SpaceKind::full6d) EXPECT_EQ(a.space.free, b.space.free);
  if (a.space.kind == SpaceKind::slice)
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(same_bits(a.space.fixed_values[k], b.space.fixed_values[k]));
  EXPECT_EQ(a.quality.count_facets, b.quality.count_facets);
}

TEST(RecordedEvalArguments, ReadBackEverySettingBitForBit) {
  std::vector<GraspEvalOptions> cases(4);
  cases[0].model.edges = 6;
  cases[0].frame.torque_scale = 40.0;
  cases[1].model.kind = ContactModelKind::sfc;
  cases[1].model.torsion_length = 0.1 + 0.2;  // not a short decimal: must still round-trip
  cases[1].model.sampling = SfcSampling::graspit;
  cases[1].frame.reference = Vec3(1.0 / 3.0, -2.5, 1e-300);
  cases[1].frame.torque_scale = 41.123456789012345;
  cases[1].space.kind = SpaceKind::projection;
  cases[1].space.free = {kTx, kFz, kTz};
  cases[2].model.kind = ContactModelKind::frictionless;
  cases[2].space.kind = SpaceKind::slice;
  cases[2].space.free = {kFx, kFy, kTz};
  cases[2].space.fixed_values = {-0.5, 1.0 / 7.0, 0.0};
  cases[2].quality.count_facets = false;
  cases[3].space.kind = SpaceKind::slice;  // the paper's slice, defaults
  for (const GraspEvalOptions& options : cases) {
    const std::string text = eval_arguments(options);
    SCOPED_TRACE(text);
    const GraspEvalOptions back = parse_recorded_eval_arguments(text);
    expect_same(options, back);
    EXPECT_EQ(eval_arguments(back), text);
  }
}

TEST(RecordedEvalArguments, RefuseWhatEvalArgumentsNeverWrites) {
  const std::string good = "--model pcwf --edges 8 --ref 0,0,0 --torque-scale 40 --space 6d";
  EXPECT_NO_THROW(parse_recorded_eval_arguments(good));
  const std::pair<std::string, std::string> bad[] = {
      {"--model pcwf --ref 0,0,0 --torque-scale 40", "no --space"},
      {"--space 6d --torque-scale 40", "no --model"},
      {"--model pcwf --space 6d", "no --torque-scale"},
      {good + " --mu 0.5", "unknown option '--mu'"},
      {good + " --edges 9", "'--edges' appears twice"},
      {"--model pcwf --edges 2 --torque-scale 40 --space 6d", "--edges expects an integer"},
      {"--model soft --torque-scale 40 --space 6d", "unknown --model 'soft'"},
      {"--model pcwf --torque-scale 4x --space 6d", "--torque-scale expects a finite number"},
      {"--model pcwf --torque-scale inf --space 6d", "--torque-scale expects a finite number"},
      {"--model pcwf --torque-scale 0 --space 6d", "--torque-scale is not positive"},
      {"--model pcwf --torque-scale 40 --space slice --free fz,tx,fz", "names 'fz' twice"},
      {"--model pcwf --torque-scale 40 --space slice --slice-at 0,0", "three numbers"},
      {"--model pcwf --torque-scale 40 --space", "'--space' has no value"},
  };
  for (const auto& [text, message] : bad) {
    try {
      parse_recorded_eval_arguments(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("gwsweep.eval_arguments: ", 0), 0u) << what;
      EXPECT_NE(what.find(message), std::string::npos) << what << "\n  expected: " << message;
    }
  }
}

}  // namespace
}  // namespace gwsweep
