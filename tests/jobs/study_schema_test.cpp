// The result schema of a study (jobs/study_schema.hpp): the column list, order and types for a
// plain study (sweep, per-finger mu, masses, random-bin sites, contacts, normals, metrics, one
// q_w per disturbance) and for a study of trials (trial, replicate, factor columns, q_w_applied);
// append_sample_row fills every column, once, with the sample's values.
#include "jobs/study_schema.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gwsweep/version.hpp"
#include "jobs/study_sample.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep {
namespace {

const std::string kSource = GWSWEEP_SOURCE_DIR;

// Tripod markers, two named sets, one extra set and one random-bins set; marker_sigma swept.
StudySpec plain_study() {
  const std::string text =
      "seed = 5\nobject = \"" + kSource +
      "/examples/objects/reference_apparatus.toml\"\n"
      "samples_per_point = 3\n[contact]\nmodel = \"pcwf\"\n[space]\nkind = \"6d\"\n"
      "[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
      "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
      "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
      "[disturbances]\nnames = [\"D1\", \"D4\"]\n"
      "[disturbances.extra.light]\nmasses = [{site = \"bin2\", mass_g = 50}]\n"
      "[disturbances.random.R2]\nsites = [\"bin0\", \"bin1\", \"bin2\", \"bin3\"]\ncount = 2\n"
      "mass_g = 100\n[perturb]\nmu = {dist = \"uniform\", lo = 0.3, hi = 0.9}\n"
      "[sweep]\nmarker_sigma = [0, 2]\n";
  return parse_study_spec(text, kSource + "/examples/studies/schema_test.toml");
}

// The tiny trials file (8 trials, factors subject, condition, block, position_in_block,
// disturbance), 2 replicates, q_w_applied from the disturbance factor, mu swept.
StudySpec trials_study() {
  const std::string text = "seed = 7\nobject = \"" + kSource +
                           "/examples/objects/reference_apparatus.toml\"\n"
                           "[grasp]\ntrials = \"" +
                           kSource +
                           "/examples/trials/tiny_trials.csv\"\nreplicates = 2\n"
                           "applied = \"disturbance\"\n[sweep]\nmu = [0.4, 0.8]\n";
  return parse_study_spec(text, kSource + "/examples/studies/schema_trials_test.toml");
}

std::vector<std::string> names_of(const TableSchema& schema) {
  std::vector<std::string> names;
  for (const ColumnSpec& c : schema) names.push_back(c.name);
  return names;
}

const ColumnSpec& column(const TableSchema& schema, const std::string& name) {
  for (const ColumnSpec& c : schema)
    if (c.name == name) return c;
  ADD_FAILURE() << "no column " << name;
  static const ColumnSpec none;
  return none;
}

int index_of(const TableSchema& schema, const std::string& name) {
  for (std::size_t i = 0; i < schema.size(); ++i)
    if (schema[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(StudySchema, PlainStudyColumnsInOrder) {
  const StudySpec spec = plain_study();
  const TableSchema schema = study_schema(spec);
  const std::vector<std::string> expected = {
      "sample",        "grid_point",   "grid_marker_sigma", "marker_sigma",
      "mu_thumb",      "mu_index",     "mu_middle",         "mass_D1_g",
      "mass_D4_g",     "mass_light_g", "mass_R2_g",         "sites_R2",
      "wrench_R2_fx",  "wrench_R2_fy", "wrench_R2_fz",      "wrench_R2_tx",
      "wrench_R2_ty",  "wrench_R2_tz", "thumb_x",           "thumb_y",
      "thumb_z",       "index_x",      "index_y",           "index_z",
      "middle_x",      "middle_y",     "middle_z",          "thumb_nx",
      "thumb_ny",      "thumb_nz",     "index_nx",          "index_ny",
      "index_nz",      "middle_nx",    "middle_ny",         "middle_nz",
      "force_closure", "q_eps",        "q_eps_signed",      "n_facets",
      "q_w_D1",        "q_w_D4",       "q_w_light",         "q_w_R2",
      "status"};
  EXPECT_EQ(names_of(schema), expected);
  EXPECT_EQ(index_of(schema, "trial"), -1);
  EXPECT_EQ(index_of(schema, "q_w_applied"), -1);
}

TEST(StudySchema, ColumnTypesAndUnits) {
  const TableSchema schema = study_schema(plain_study());
  EXPECT_EQ(column(schema, "sample").type, PhysicalType::int64);
  EXPECT_EQ(column(schema, "grid_point").type, PhysicalType::int32);
  EXPECT_EQ(column(schema, "n_facets").type, PhysicalType::int32);
  EXPECT_EQ(column(schema, "force_closure").type, PhysicalType::boolean);
  for (const char* name : {"grid_marker_sigma", "marker_sigma", "mu_thumb", "mass_R2_g", "middle_z",
                           "thumb_nx", "q_eps", "q_eps_signed", "q_w_light"})
    EXPECT_EQ(column(schema, name).type, PhysicalType::float64) << name;
  EXPECT_EQ(column(schema, "sites_R2").type, column(schema, "status").type);
  EXPECT_EQ(column(schema, "sites_R2").logical, LogicalType::string);
  EXPECT_EQ(column(schema, "grid_marker_sigma").unit, "mm");
  EXPECT_EQ(column(schema, "marker_sigma").unit, "mm");
  EXPECT_EQ(column(schema, "thumb_x").unit, "mm");
  EXPECT_EQ(column(schema, "thumb_nx").unit, "");
  EXPECT_EQ(column(schema, "mass_D1_g").unit, "g");
  EXPECT_EQ(column(schema, "q_eps").unit, "N");
  EXPECT_EQ(column(schema, "q_w_D4").unit, "N");
  for (const ColumnSpec& c : schema) EXPECT_FALSE(c.description.empty()) << c.name;
}

TEST(StudySchema, StudyOfTrialsHasTrialReplicateFactorsAndQwApplied) {
  const StudySpec spec = trials_study();
  ASSERT_TRUE(spec.trials);
  const TableSchema schema = study_schema(spec);
  const std::vector<std::string> names = names_of(schema);
  ASSERT_GE(names.size(), 10u);
  const std::vector<std::string> head(names.begin(), names.begin() + 10);
  const std::vector<std::string> expected_head = {
      "sample", "grid_point",        "trial",       "replicate", "subject", "condition",
      "block",  "position_in_block", "disturbance", "grid_mu"};
  EXPECT_EQ(head, expected_head);
  EXPECT_EQ(column(schema, "trial").logical, LogicalType::string);
  EXPECT_EQ(column(schema, "replicate").type, PhysicalType::int32);
  EXPECT_EQ(column(schema, "block").logical, LogicalType::string);  // factors are text
  // Every disturbance named by the factor gets a q_w column; q_w_applied comes after them all,
  // just before status.
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[names.size() - 2], "q_w_applied");
  EXPECT_EQ(names.back(), "status");
  for (const char* d : {"q_w_D1", "q_w_D2", "q_w_D3", "q_w_D4"}) {
    EXPECT_GE(index_of(schema, d), 0) << d;
    EXPECT_LT(index_of(schema, d), index_of(schema, "q_w_applied")) << d;
  }
  EXPECT_EQ(column(schema, "q_w_applied").unit, "N");
  // Fingers come from the trials file, in its order.
  EXPECT_LT(index_of(schema, "thumb_x"), index_of(schema, "index_x"));
  EXPECT_LT(index_of(schema, "index_x"), index_of(schema, "middle_x"));
}

// A record with a distinct value in every metric, appended as one row.
SampleRecord record_for(const StudySpec& spec, std::uint64_t index) {
  SampleRecord r;
  draw_sample(spec, index, r.drawn);
  r.quality.force_closure = true;
  r.quality.q_eps = 1.25;
  r.quality.q_eps_signed = 1.25;
  r.quality.n_facets = 321;
  for (std::size_t k = 0; k < spec.disturbances.size(); ++k)
    r.q_w.push_back(k == 1 ? std::numeric_limits<double>::infinity()
                           : 10.0 + static_cast<double>(k));
  return r;
}

void expect_every_column_filled_once(const TableSchema& schema, const RowBatch& batch,
                                     std::size_t rows) {
  ASSERT_EQ(batch.columns.size(), schema.size());
  for (std::size_t c = 0; c < schema.size(); ++c)
    EXPECT_EQ(column_size(batch.columns[c]), rows) << schema[c].name;
}

TEST(StudySchema, AppendSampleRowFillsEveryColumnOfAPlainStudy) {
  const StudySpec spec = plain_study();
  const TableSchema schema = study_schema(spec);
  RowBatch batch = RowBatch::for_schema(schema);
  const std::uint64_t index = 4;  // grid point 1 (marker_sigma 2), sample 1 within it
  const SampleRecord r = record_for(spec, index);
  append_sample_row(spec, r, batch);
  expect_every_column_filled_once(schema, batch, 1);
  const auto d = [&](const std::string& name) {
    return batch.values<double>(static_cast<std::size_t>(index_of(schema, name)))[0];
  };
  EXPECT_EQ(batch.values<std::int64_t>(0)[0], 4);
  EXPECT_EQ(batch.values<std::int32_t>(1)[0], 1);
  EXPECT_EQ(d("grid_marker_sigma"), 2.0);
  EXPECT_EQ(d("marker_sigma"), 2.0);
  EXPECT_EQ(d("mu_index"), r.drawn.mu[1]);
  EXPECT_EQ(d("mass_light_g"), r.drawn.masses_g[2]);
  EXPECT_EQ(d("middle_y"), r.drawn.contacts[2].point[1]);
  EXPECT_EQ(d("thumb_nz"), r.drawn.contacts[0].normal[2]);
  EXPECT_EQ(d("q_eps"), 1.25);
  EXPECT_EQ(d("q_w_D1"), 10.0);
  EXPECT_TRUE(std::isinf(d("q_w_D4")));
  EXPECT_EQ(d("q_w_R2"), 13.0);
  EXPECT_EQ(batch.values<bool>(static_cast<std::size_t>(index_of(schema, "force_closure")))[0],
            true);
  EXPECT_EQ(batch.values<std::int32_t>(static_cast<std::size_t>(index_of(schema, "n_facets")))[0],
            321);
  // The random bins' sites: `count` distinct candidates joined by '+'.
  const std::string sites =
      batch.values<std::string>(static_cast<std::size_t>(index_of(schema, "sites_R2")))[0];
  ASSERT_EQ(r.drawn.bins[3].size(), 2u);
  EXPECT_EQ(sites,
            spec.random_bins[3]->sites[static_cast<std::size_t>(r.drawn.bins[3][0])].name + "+" +
                spec.random_bins[3]->sites[static_cast<std::size_t>(r.drawn.bins[3][1])].name);
  EXPECT_EQ(batch.values<std::string>(schema.size() - 1)[0], "ok");
  // A second row keeps every column equally long.
  append_sample_row(spec, record_for(spec, 0), batch);
  expect_every_column_filled_once(schema, batch, 2);
}

TEST(StudySchema, AppendSampleRowFillsEveryColumnOfAStudyOfTrials) {
  const StudySpec spec = trials_study();
  const TableSchema schema = study_schema(spec);
  RowBatch batch = RowBatch::for_schema(schema);
  const std::uint64_t index = spec.samples_per_point + 5;  // grid point 1: trial 2, replicate 1
  const SampleRecord r = record_for(spec, index);
  append_sample_row(spec, r, batch);
  expect_every_column_filled_once(schema, batch, 1);
  const TrialRecord& trial = spec.trials->trials[2];
  EXPECT_EQ(batch.values<std::string>(2)[0], trial.id);
  EXPECT_EQ(batch.values<std::int32_t>(3)[0], 1);
  for (std::size_t f = 0; f < trial.factors.size(); ++f)
    EXPECT_EQ(batch.values<std::string>(4 + f)[0], trial.factors[f])
        << spec.trials->factor_names[f];
  // q_w_applied repeats the q_w of the trial's applied disturbance.
  const int applied = spec.trial_applied[2];
  EXPECT_EQ(spec.disturbances[static_cast<std::size_t>(applied)].name, trial.factors[4]);
  const double q_applied = batch.values<double>(schema.size() - 2)[0];
  const double q_expected = r.q_w[static_cast<std::size_t>(applied)];
  if (std::isinf(q_expected))
    EXPECT_TRUE(std::isinf(q_applied));
  else
    EXPECT_EQ(q_applied, q_expected);
}

TEST(StudySchema, KeyValueMetadata) {
  const StudySpec spec = plain_study();
  const std::vector<KeyValue> kv = study_key_value_metadata(spec);
  std::vector<std::string> keys;
  for (const KeyValue& k : kv) keys.push_back(k.key);
  // R2 (random bins) is drawn per sample: its wrench is in the rows, not in the metadata.
  EXPECT_EQ(
      keys,
      (std::vector<std::string>{
          "gwsweep.study_file", "gwsweep.study_toml", "gwsweep.seed", "gwsweep.total_samples",
          "gwsweep.version", "gwsweep.study_sha256", "gwsweep.object_file", "gwsweep.object_toml",
          "gwsweep.object_sha256", "gwsweep.torque_reference_mm", "gwsweep.torque_scale_mm",
          "gwsweep.contact_model", "gwsweep.eval_arguments", "gwsweep.disturbance.D1",
          "gwsweep.disturbance.D4", "gwsweep.disturbance.light", "gwsweep.source_commit"}));
  EXPECT_EQ(kv[1].value, spec.text);
  EXPECT_EQ(kv[2].value, "5");
  EXPECT_EQ(kv[3].value, "6");
  // The project's version, as the build defines it (a missing definition once wrote "unknown").
  EXPECT_EQ(kv[4].value, GWSWEEP_VERSION);
  EXPECT_TRUE(std::filesystem::path(kv[0].value).is_absolute());
}

}  // namespace
}  // namespace gwsweep
