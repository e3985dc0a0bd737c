// Disturbance sets in study files ([disturbances.sets.NAME], [disturbances] set_names naming the
// object file's [disturbance_sets.NAME]): their members, their columns in both norms, and one
// error line naming file, line and field for each kind of bad set.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/formats/input_error.hpp"
#include "jobs/study_sample.hpp"
#include "jobs/study_schema.hpp"
#include "jobs/study_spec.hpp"
#include "testing/oracles/allocation_counter.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/study_text.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

std::string study_text(const std::string& tables) {
  return testing_support::minimal_study_text("", tables, /*with_disturbances=*/true);
}

std::string error_of(const std::string& text) { return testing_support::study_error_of(text); }

const std::string kTenBins =
    "sites = [\"bin0\", \"bin1\", \"bin2\", \"bin3\", \"bin4\", \"bin5\", \"bin6\", \"bin7\", "
    "\"bin8\", \"bin9\"]\n";

TEST(StudySets, EveryKindOfSetHasItsMembersAndColumns) {
  const StudySpec spec = parse_study_spec(
      study_text("[disturbances.sets.pairs]\nkind = \"combinations\"\n" + kTenBins +
                 "count = 2\nmass_g = 100\n"
                 "[disturbances.sets.pushes]\nkind = \"list\"\n"
                 "wrenches = [[0, 0, -2, 0, 0, 0], [1, 0, 0, 0, 0, 10]]\n"
                 "[disturbances.sets.box]\nkind = \"polytope\"\n"
                 "vertices = [[0, 0, -1, 0, 0, 0], [0, 0, -3, 0, 0, 0], [0, 0, -1, 20, 0, 0]]\n"),
      "study.toml");
  ASSERT_EQ(spec.disturbance_sets.size(), 3u);
  EXPECT_EQ(spec.disturbance_sets[0].members.size(), 45u);
  EXPECT_EQ(spec.disturbance_sets[1].members.size(), 2u);
  EXPECT_EQ(spec.disturbance_sets[1].members[1].torque.z(), 10.0);
  EXPECT_EQ(spec.disturbance_sets[2].kind, DisturbanceSetKind::polytope);
  const TableSchema schema = study_schema(spec);
  const auto has = [&](const std::string& name) {
    return std::any_of(schema.begin(), schema.end(),
                       [&](const ColumnSpec& c) { return c.name == name; });
  };
  for (const char* set : {"pairs", "pushes", "box"}) {
    EXPECT_TRUE(has(std::string("q_w_worst_") + set)) << set;
    EXPECT_TRUE(has(std::string("resisted_fraction_") + set)) << set;
    EXPECT_TRUE(has(std::string("tws_scale_") + set)) << set;
  }
}

TEST(StudySets, LinfColumnsCarryTheNorm) {
  const StudySpec spec = parse_study_spec(
      study_text("[metrics]\nnorm = \"linf\"\n[disturbances.sets.pushes]\nkind = \"list\"\n"
                 "wrenches = [[0, 0, -2, 0, 0, 0]]\n"),
      "study.toml");
  const TableSchema schema = study_schema(spec);
  std::vector<std::string> names;
  for (const ColumnSpec& c : schema) names.push_back(c.name);
  for (const char* name : {"q_w_worst_linf_pushes", "resisted_fraction_linf_pushes",
                           "tws_scale_linf_pushes", "q_w_linf_D1", "q_eps_linf"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  EXPECT_EQ(std::find(names.begin(), names.end(), "q_w_worst_pushes"), names.end());
}

TEST(StudySets, SetNamesTakeTheObjectFilesSets) {
  // The bundled apparatus's own set (every 2 of its 10 bins) plus one more of a copy of it.
  testing_support::TempDir dir("study_sets");
  const std::string object_text =
      testing_support::file_bytes(testing_support::reference_object_path()) +
      "\n[disturbance_sets.one_of_ten]\nkind = \"combinations\"\n" + kTenBins +
      "count = 1\nmass_g = 100\n";
  const std::string object = dir.write("object.toml", object_text).string();
  std::string text = study_text("[disturbances]\n");
  text.replace(text.find(testing_support::reference_object_path()),
               testing_support::reference_object_path().size(), object);
  // [disturbances] is already in the text: add set_names to it.
  text.replace(text.find("names = [\"D1\", \"D4\"]\n[disturbances]\n"),
               std::string("names = [\"D1\", \"D4\"]\n[disturbances]\n").size(),
               "names = [\"D1\", \"D4\"]\nset_names = [\"two_weights\", \"one_of_ten\"]\n");
  const StudySpec spec = parse_study_spec(text, (dir.path() / "study.toml").string());
  ASSERT_EQ(spec.disturbance_sets.size(), 2u);
  EXPECT_EQ(spec.disturbance_sets[0].name, "two_weights");
  EXPECT_EQ(spec.disturbance_sets[0].members.size(), 45u);
  EXPECT_EQ(spec.disturbance_sets[1].name, "one_of_ten");
  EXPECT_EQ(spec.disturbance_sets[1].members.size(), 10u);
  EXPECT_EQ(spec.object.disturbance_sets.size(), 2u);

  std::string unknown = text;
  const std::string listed = "[\"two_weights\", \"one_of_ten\"]";
  unknown.replace(unknown.find(listed), listed.size(), "[\"three\"]");
  try {
    parse_study_spec(unknown, "study.toml");
    ADD_FAILURE() << "an unknown set name must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "field 'disturbances.set_names[0]': unknown disturbance set 'three'"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("known: two_weights, one_of_ten"), std::string::npos)
        << e.what();
  }
}

struct BadSet {
  const char* label;
  std::string table;
  const char* expected;
};

void PrintTo(const BadSet& c, std::ostream* os) { *os << c.label; }

class StudySetErrors : public ::testing::TestWithParam<BadSet> {};

TEST_P(StudySetErrors, NameFileLineAndField) {
  const std::string message = error_of(study_text(GetParam().table));
  EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
  EXPECT_EQ(message.rfind("study.toml:", 0), 0u) << message;
  // The line is the set's own, or [disturbances] (line 8) for a clash between columns.
  EXPECT_GE(std::stoi(message.substr(11)), 8) << message;  // [disturbances] is line 8
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

const std::string kSet = "[disturbances.sets.S]\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, StudySetErrors,
    ::testing::Values(
        BadSet{"empty_list", kSet + "kind = \"list\"\nwrenches = []\n",
               "field 'disturbances.sets.S.wrenches': is empty"},
        BadSet{"empty_vertices", kSet + "kind = \"polytope\"\nvertices = []\n",
               "field 'disturbances.sets.S.vertices': is empty"},
        BadSet{"empty_sites", kSet + "kind = \"combinations\"\nsites = []\ncount = 1\nmass_g = 1\n",
               "field 'disturbances.sets.S.sites': is empty"},
        BadSet{
            "k_greater_than_n",
            kSet +
                "kind = \"combinations\"\nsites = [\"bin0\", \"bin1\"]\ncount = 3\nmass_g = 100\n",
            "field 'disturbances.sets.S.count': must be in [1, 2] (the number of sites), got 3"},
        BadSet{
            "unknown_site",
            kSet +
                "kind = \"combinations\"\nsites = [\"bin0\", \"bin99\"]\ncount = 1\nmass_g = 1\n",
            "field 'disturbances.sets.S.sites[1]': unknown site 'bin99'"},
        BadSet{
            "repeated_site",
            kSet + "kind = \"combinations\"\nsites = [\"bin0\", \"bin0\"]\ncount = 1\nmass_g = 1\n",
            "field 'disturbances.sets.S.sites[1]': appears twice"},
        BadSet{"nan_component", kSet + "kind = \"list\"\nwrenches = [[0, 0, nan, 0, 0, 0]]\n",
               "field 'disturbances.sets.S.wrenches[0][2]'"},
        BadSet{"five_numbers", kSet + "kind = \"polytope\"\nvertices = [[0, 0, 1, 0, 0]]\n",
               "field 'disturbances.sets.S.vertices[0]': must be 6 numbers"},
        BadSet{"zero_mass",
               kSet + "kind = \"combinations\"\nsites = [\"bin0\"]\ncount = 1\nmass_g = 0\n",
               "field 'disturbances.sets.S.mass_g': must be > 0"},
        BadSet{"unknown_kind", kSet + "kind = \"cone\"\n",
               "field 'disturbances.sets.S.kind': unknown kind 'cone' (expected list, "
               "combinations or polytope)"},
        BadSet{"key_of_another_kind",
               kSet + "kind = \"list\"\nwrenches = [[0, 0, 1, 0, 0, 0]]\ncount = 2\n",
               "field 'disturbances.sets.S.count': unknown key"},
        BadSet{"set_listed_twice",
               "[disturbances.sets.D1]\nkind = \"list\"\nwrenches = [[0, 0, 1, 0, 0, 0]]\n"
               "[disturbances.sets.q]\nkind = \"list\"\nwrenches = [[0, 0, 1, 0, 0, 0]]\n"
               "[disturbances.extra.worst_q]\nmasses = [{site = \"bin0\", mass_g = 1}]\n",
               "the output column 'q_w_worst_q' of disturbance set 'q' would appear twice"}),
    [](const auto& info) { return std::string(info.param.label); });

// More members than the documented limit (4096): 4097 listed wrenches, and C(20, 10) = 184756
// combinations of an object with twenty sites.
TEST(StudySets, MoreMembersThanTheLimitAreRefused) {
  std::string list = kSet + "kind = \"list\"\nwrenches = [";
  for (int i = 0; i < 4097; ++i) list += "[0, 0, -1, 0, 0, 0],";
  list += "]\n";
  const std::string message = error_of(study_text(list));
  EXPECT_NE(message.find("field 'disturbances.sets.S.wrenches': lists 4097 wrenches, more than "
                         "4096 (the most members a set may have)"),
            std::string::npos)
      << message;

  testing_support::TempDir dir("study_sets_limit");
  std::string object =
      "mass_g = 100\n[surface]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 40\n"
      "[sites]\n";
  std::string sites = "sites = [";
  for (int i = 0; i < 20; ++i) {
    object += "s" + std::to_string(i) + " = [" + std::to_string(i) + ", 0, -50]\n";
    sites += std::string(i ? ", " : "") + "\"s" + std::to_string(i) + "\"";
  }
  const std::string object_path = dir.write("object.toml", object).string();
  const std::string text =
      "seed = 1\nobject = \"" + object_path +
      "\"\nsamples_per_point = 1\n[grasp]\n"
      "contacts = [{finger = \"a\", point = [40, 0, 0], normal = [-1, 0, 0]}]\n"
      "[disturbances.sets.big]\nkind = \"combinations\"\n" +
      sites + "]\ncount = 10\nmass_g = 1\n";
  const std::string big = error_of(text);
  EXPECT_NE(big.find("study.toml:9: field 'disturbances.sets.big.count': C(20, 10) combinations "
                     "are more than 4096 (the most members a set may have)"),
            std::string::npos)
      << big;
}

// The sets' members are evaluated with the sample, in the evaluator's buffers: after warm-up,
// computing the samples again allocates nothing, in both norms.
TEST(StudySets, ComputingSamplesWithSetsAllocatesNothingAfterWarmUp) {
  for (const std::string norm : {"l1", "linf"}) {
    const StudySpec spec = parse_study_spec(
        study_text("[metrics]\nnorm = \"" + norm + "\"\n[disturbances.sets.pairs]\n" +
                   "kind = \"combinations\"\n" + kTenBins + "count = 2\nmass_g = 100\n" +
                   "[perturb]\nmu = {dist = \"uniform\", lo = 0.4, hi = 0.9}\n"),
        "study.toml");
    GraspEvaluator evaluator(spec.eval, evaluator_disturbances(spec));
    SampleRecord record;
    // Warm-up on the samples measured: the L-infinity workspace grows to the largest grasp seen,
    // so a new, larger grasp may still grow it (the kernel's contract), the same ones never.
    for (std::uint64_t s = 0; s < 8; ++s) compute_sample(spec, s, evaluator, record);
    const long before = test::heap_allocations();
    for (std::uint64_t s = 0; s < 8; ++s) compute_sample(spec, s, evaluator, record);
    EXPECT_EQ(test::heap_allocations(), before) << norm;
    ASSERT_EQ(record.sets.size(), 1u);
    ASSERT_EQ(record.q_w.size(), 2u + 45u);
    EXPECT_EQ(record.sets[0].q_w_worst,
              *std::max_element(record.q_w.begin() + 2, record.q_w.end()));
    // A study evaluator without the members is a caller's mistake, caught.
    GraspEvaluator short_of_members(spec.eval, spec.nominal_disturbances);
    EXPECT_THROW(compute_sample(spec, 0, short_of_members, record), std::logic_error);
  }
}

}  // namespace
}  // namespace gwsweep
