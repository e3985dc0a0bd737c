// ResultRowGrasps rebuilds a study's rows from the result file alone: evaluating the rebuilt
// contacts with the rebuilt settings and disturbances gives every stored metric bit for bit, for
// studies of markers (disturbances drawn per sample: random bins, mass noise) and of trials
// (fixed disturbances from the metadata; trial and replicate ids). A table that lacks what a
// rebuild needs (an older file) is refused at once, naming what is missing.
#include "jobs/result_row_grasp.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "parquet/parquet_reader.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
using testing_support::run_gwsweep;
using testing_support::shell_quoted;

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

struct Table {
  TableSchema schema;
  RowBatch rows;
  std::vector<KeyValue> metadata;
};

class ResultRowGraspTest : public ::testing::Test {
 protected:
  Table run(const std::string& name, const std::string& study_text) {
    const fs::path study = dir_.write(name + ".toml", study_text);
    const fs::path out = dir_.path() / (name + ".parquet");
    const auto r =
        run_gwsweep("run " + shell_quoted(study.string()) + " --out " + shell_quoted(out.string()),
                    dir_.path());
    EXPECT_EQ(r.status, 0) << r.err;
    ParquetReader reader(out.string());
    return {reader.schema(), reader.read_all(), reader.key_value_metadata()};
  }

  // Every row with a grasp, evaluated from its rebuild, gives the file's numbers exactly.
  std::size_t expect_rows_recompute(const Table& t) {
    const ResultRowGrasps grasps("t.parquet", t.schema, t.rows, t.metadata);
    std::size_t checked = 0;
    for (std::size_t r = 0; r < grasps.num_rows(); ++r) {
      const ResultRowGrasp g = grasps.rebuild(r);
      if (g.status != "ok") continue;
      GraspEvaluator evaluator(g.options, g.disturbances);
      std::vector<double> q_w(g.disturbances.size());
      const QualityResult q = evaluator.evaluate(g.contacts, q_w);
      EXPECT_EQ(q.force_closure, g.force_closure) << "row " << r;
      EXPECT_TRUE(same_bits(q.q_eps, g.q_eps)) << "row " << r << ": " << q.q_eps << " " << g.q_eps;
      if (g.options.norm == GwsNorm::l1) {  // an L-infinity study stores neither
        EXPECT_TRUE(same_bits(q.q_eps_signed, g.q_eps_signed)) << "row " << r;
        EXPECT_EQ(q.n_facets, g.n_facets) << "row " << r;
      }
      for (std::size_t k = 0; k < q_w.size(); ++k)
        EXPECT_TRUE(same_bits(q_w[k], g.q_w[k])) << "row " << r << " q_w_" << g.disturbances[k].name
                                                 << ": " << q_w[k] << " " << g.q_w[k];
      ++checked;
    }
    return checked;
  }

  testing_support::TempDir dir_{"result_row_grasp"};
};

TEST_F(ResultRowGraspTest, MarkersWithDrawnDisturbancesRecomputeBitForBit) {
  const Table t = run(
      "markers", "seed = 11\nobject = \"" + kApparatus +
                     "\"\nsamples_per_point = 10\n[contact]\nmodel = \"pcwf\"\nedges = 6\n"
                     "[space]\nkind = \"projection\"\n"
                     "[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
                     "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
                     "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
                     "[disturbances]\nnames = [\"D1\", \"D4\"]\n"
                     "[disturbances.random.R2]\nsites = [\"bin0\", \"bin3\", \"bin5\"]\n"
                     "count = 2\nmass_g = 100\n[perturb]\nmarker_sigma = 1.5\n"
                     "mu = {dist = \"uniform\", lo = 0.3, hi = 0.9}\n"
                     "[sweep]\nmass_rel_sd = [0, 0.1]\n");
  EXPECT_EQ(expect_rows_recompute(t), 20u);
  const ResultRowGrasps grasps("t.parquet", t.schema, t.rows, t.metadata);
  EXPECT_EQ(grasps.disturbance_names(), (std::vector<std::string>{"D1", "D4", "R2"}));
  const ResultRowGrasp g = grasps.rebuild(13);
  EXPECT_EQ(g.sample, 13);
  EXPECT_EQ(g.grid_point, 1);
  EXPECT_FALSE(g.trial);
  EXPECT_EQ(g.fingers, (std::vector<std::string>{"thumb", "index", "middle"}));
  EXPECT_EQ(g.options.space.kind, SpaceKind::projection);
  EXPECT_EQ(g.options.model.edges, 6);
}

TEST_F(ResultRowGraspTest, TrialsWithFixedDisturbancesRecomputeBitForBit) {
  const Table t = run("trials", "seed = 3\nobject = \"" + kApparatus +
                                    "\"\n[contact]\nmodel = \"sfc\"\ntorsion_length = 5.0\n"
                                    "[space]\nkind = \"slice\"\n[grasp]\ntrials = \"" +
                                    kSource +
                                    "/examples/trials/tiny_trials.csv\"\nreplicates = 2\n"
                                    "[sweep]\nmu = [0.4, 0.6]\nmarker_sigma = [0, 2]\n");
  EXPECT_EQ(expect_rows_recompute(t), t.rows.num_rows());
  const ResultRowGrasps grasps("t.parquet", t.schema, t.rows, t.metadata);
  const ResultRowGrasp g = grasps.rebuild(3);
  ASSERT_TRUE(g.trial);
  ASSERT_TRUE(g.replicate);
  EXPECT_EQ(g.options.space.kind, SpaceKind::slice);
  EXPECT_EQ(g.options.model.kind, ContactModelKind::sfc);
  for (const Contact& c : g.contacts) EXPECT_EQ(c.mu, 0.4);  // grid point 0 sweeps mu = 0.4
}

// A disturbance set's columns (q_w_worst_<S>, ...) are reductions of its members, not
// disturbances: the plain disturbances still rebuild bit for bit beside them, in either norm (an
// L-infinity study's stored metrics are its q_eps_linf and q_w_linf_<D>).
TEST_F(ResultRowGraspTest, SetColumnsAreNoDisturbancesInEitherNorm) {
  const std::string base =
      "seed = 5\nobject = \"" + kApparatus +
      "\"\nsamples_per_point = 4\n[space]\nkind = \"projection\"\n"
      "[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
      "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
      "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
      "[disturbances]\nnames = [\"D1\"]\n"
      "[disturbances.sets.pushes]\nkind = \"list\"\n"
      "wrenches = [[0, 0, -2, 0, 0, 0], [1, 0, 0, 0, 0, 10]]\n";
  const Table t = run("sets", base);
  EXPECT_EQ(expect_rows_recompute(t), 4u);
  const ResultRowGrasps grasps("t.parquet", t.schema, t.rows, t.metadata);
  EXPECT_EQ(grasps.disturbance_names(), (std::vector<std::string>{"D1"}));

  const Table linf = run("linf", base + "[metrics]\nnorm = \"linf\"\n");
  EXPECT_EQ(expect_rows_recompute(linf), 4u);
  const ResultRowGrasps linf_grasps("linf.parquet", linf.schema, linf.rows, linf.metadata);
  EXPECT_EQ(linf_grasps.disturbance_names(), (std::vector<std::string>{"D1"}));
  EXPECT_EQ(linf_grasps.rebuild(0).options.norm, GwsNorm::linf);
}

TEST_F(ResultRowGraspTest, ATableWithoutProvenanceIsRefusedNamingWhatIsMissing) {
  const Table t = run("fixed", "seed = 3\nobject = \"" + kApparatus +
                                   "\"\nsamples_per_point = 2\n[grasp]\nmarkers = ["
                                   "{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
                                   "  {finger = \"index\", position = [20.67, 35.81, -15.05]}]\n"
                                   "[disturbances]\nnames = [\"D1\"]\n");
  const auto refused = [&](const Table& changed, const std::string& message) {
    try {
      ResultRowGrasps("old.parquet", changed.schema, changed.rows, changed.metadata);
      ADD_FAILURE() << "accepted; expected: " << message;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("old.parquet: ", 0), 0u) << what;
      EXPECT_NE(what.find(message), std::string::npos) << what << "\n  expected: " << message;
    }
  };
  const auto without_key = [&](const std::string& key) {
    Table c = t;
    std::erase_if(c.metadata, [&](const KeyValue& kv) { return kv.key == key; });
    return c;
  };
  const auto without_column = [&](const std::string& name) {
    Table c = t;
    for (std::size_t i = 0; i < c.schema.size(); ++i)
      if (c.schema[i].name == name) {
        c.schema.erase(c.schema.begin() + static_cast<long>(i));
        c.rows.columns.erase(c.rows.columns.begin() + static_cast<long>(i));
        return c;
      }
    ADD_FAILURE() << "no column " << name;
    return c;
  };
  EXPECT_NO_THROW(ResultRowGrasps("t.parquet", t.schema, t.rows, t.metadata));
  refused(without_key("gwsweep.eval_arguments"),
          "no gwsweep.eval_arguments in its metadata (the evaluation settings) (a file written by "
          "an older gwsweep");
  refused(without_key("gwsweep.disturbance.D1"),
          "disturbance D1 has neither wrench_D1_* columns nor metadata gwsweep.disturbance.D1");
  refused(without_column("index_nz"), "no column 'index_nz' (the inward normal at index)");
  refused(without_column("status"), "no column 'status'");
  Table bad = t;
  for (KeyValue& kv : bad.metadata)
    if (kv.key == "gwsweep.disturbance.D1") kv.value = "0,0,-1.962,0,0";
  refused(bad, "metadata gwsweep.disturbance.D1 is not a wrench fx,fy,fz,tx,ty,tz");
  bad = t;
  for (KeyValue& kv : bad.metadata)
    if (kv.key == "gwsweep.eval_arguments") kv.value += " --norm l2";
  refused(bad, "gwsweep.eval_arguments: unknown --norm 'l2'");
}

}  // namespace
}  // namespace gwsweep
