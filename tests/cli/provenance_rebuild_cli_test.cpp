// Provenance (issue 17 item 4): a study's result file alone is enough to recompute any row. The
// test runs a study with per-sample draws of everything (marker noise, mu, mass noise on a fixed
// set, random bins), then rebuilds sampled rows from nothing but the file: the contacts and mu
// from the row, the evaluation settings from gwsweep.eval_arguments, each disturbance's wrench
// from its wrench_<D>_* columns (drawn per sample) or from gwsweep.disturbance.<D> (fixed), the
// members of the disturbance set `pairs` from gwsweep.disturbance_set.pairs, and evaluates them
// with `gwsweep eval` (--norm linf too, from the eval arguments of a [metrics] norm = "linf" study). Every metric must come back bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "io/sha256.hpp"
#include "jobs/result_row_grasp.hpp"
#include "parquet/parquet_reader.hpp"
#include "tests/support/cli_test_support.hpp"

namespace gwsweep::cli_test {
namespace {

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";

std::string shortest(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// The study: three markers on the reference sphere, the fixed sets D1 and D4 and R2 (two
// weights in random bins). With `mass_noise`, the second grid point perturbs every mass, so every
// set is drawn per sample; without it, mass_rel_sd is swept over the single value 0, so D1's and
// D4's wrenches are the same in every row and are recorded once, in the metadata.
std::string study_text(const std::string& contact, const std::string& space, bool mass_noise) {
  return "seed = 2026\nobject = \"" + kApparatus + "\"\nsamples_per_point = 12\n" + contact +
         space +
         "[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
         "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
         "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
         "[disturbances]\nnames = [\"D1\", \"D4\"]\n"
         "[disturbances.random.R2]\nsites = [\"bin0\", \"bin3\", \"bin5\", \"bin7\"]\ncount = 2\n"
         "mass_g = 100\n"
         "[disturbances.sets.pairs]\nkind = \"combinations\"\n"
         "sites = [\"bin0\", \"bin3\", \"bin5\", \"bin7\"]\ncount = 2\nmass_g = 100\n"
         "[perturb]\nmarker_sigma = 1.5\n"
         "mu = {dist = \"uniform\", lo = 0.3, hi = 0.9}\n[sweep]\n" +
         (mass_noise ? "mass_rel_sd = [0, 0.1]\n" : "mass_rel_sd = [0]\n");
}

struct Variant {
  const char* name;
  std::string contact;
  std::string space;
  bool mass_noise = true;
  bool linf = false;  ///< [metrics] norm = "linf": the L-infinity columns, rebuilt by --norm linf
};

class ProvenanceRebuild : public TempDirTest, public ::testing::WithParamInterface<Variant> {};

TEST_P(ProvenanceRebuild, RowsRecomputeBitForBitFromTheFileAlone) {
  const Variant& variant = GetParam();
  const std::string metrics = variant.linf ? "[metrics]\nnorm = \"linf\"\n" : "";
  const std::string study =
      write("study.toml", study_text(variant.contact + metrics, variant.space, variant.mass_noise));
  const std::string out = (dir_ / "results.parquet").string();
  const Result run = run_gwsweep("run " + quoted(study) + " --out " + quoted(out), dir_);
  ASSERT_EQ(run.status, 0) << run.err;

  ParquetReader reader(out);
  std::map<std::string, std::string> meta;
  for (const KeyValue& kv : reader.key_value_metadata()) meta[kv.key] = kv.value;
  // The inputs are recorded with their fingerprints.
  EXPECT_EQ(meta.at("gwsweep.object_toml"), file_bytes(kApparatus));
  EXPECT_EQ(meta.at("gwsweep.object_sha256"), sha256_hex_of_file(kApparatus));
  EXPECT_EQ(meta.at("gwsweep.study_sha256"), sha256_hex_of_file(study));
  EXPECT_FALSE(meta.at("gwsweep.source_commit").empty());
  // Mass noise at one grid point makes every set drawn: no fixed wrench in the metadata. Random
  // bins are always drawn.
  EXPECT_EQ(meta.count("gwsweep.disturbance.D1"), variant.mass_noise ? 0u : 1u);
  EXPECT_EQ(meta.count("gwsweep.disturbance.D4"), variant.mass_noise ? 0u : 1u);
  EXPECT_EQ(meta.count("gwsweep.disturbance.R2"), 0u);
  const std::string arguments = meta.at("gwsweep.eval_arguments");
  EXPECT_EQ(arguments.find("--norm linf") != std::string::npos, variant.linf) << arguments;

  const TableSchema& schema = reader.schema();
  const RowBatch rows = reader.read_all();
  const auto col = [&](const std::string& name) {
    for (std::size_t c = 0; c < schema.size(); ++c)
      if (schema[c].name == name) return c;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const auto value = [&](const std::string& name, std::size_t row) {
    return rows.values<double>(col(name))[row];
  };
  const std::size_t n = rows.values<std::int64_t>(0).size();
  ASSERT_EQ(n, variant.mass_noise ? 24u : 12u);  // 12 samples per grid point

  // The rebuild is the library's (jobs/result_row_grasp.hpp, which plot gws --results and the
  // report draw with); `gwsweep eval` then evaluates it independently of the study runner.
  const ResultRowGrasps grasps(out, schema, rows, reader.key_value_metadata());
  ASSERT_EQ(grasps.disturbance_names(), (std::vector<std::string>{"D1", "D4", "R2"}));
  std::mt19937 pick(7);
  int rebuilt = 0;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const std::size_t r = pick() % n;
    if (rows.values<std::string>(col("status"))[r] != "ok") continue;
    const ResultRowGrasp grasp = grasps.rebuild(r);
    std::string csv = "grasp,x,y,z,nx,ny,nz,mu\n";
    for (const Contact& c : grasp.contacts)
      csv += "row," + shortest(c.point.x()) + ',' + shortest(c.point.y()) + ',' +
             shortest(c.point.z()) + ',' + shortest(c.normal.x()) + ',' + shortest(c.normal.y()) +
             ',' + shortest(c.normal.z()) + ',' + shortest(c.mu) + '\n';
    const std::string grasps_csv = write("row.csv", csv);
    std::string disturbances;
    for (const Disturbance& d : grasp.disturbances)
      disturbances += " --disturbance " + shortest(d.force.x()) + ',' + shortest(d.force.y()) +
                      ',' + shortest(d.force.z()) + ',' + shortest(d.torque.x()) + ',' +
                      shortest(d.torque.y()) + ',' + shortest(d.torque.z());
    // The set's members, recorded as eval --disturbance-set takes them (a list of wrenches).
    const std::string set = meta.at("gwsweep.disturbance_set.pairs");
    EXPECT_EQ(std::count(set.begin(), set.end(), ';'), 5) << set;  // C(4, 2) = 6 members
    disturbances += " --disturbance-set " + quoted(set);
    const std::string table = (dir_ / "row_out.csv").string();
    const Result eval = run_gwsweep(
        "eval " + quoted(grasps_csv) + " " + arguments + disturbances + " --out " + quoted(table),
        dir_);
    ASSERT_EQ(eval.status, 0) << eval.err << "\n" << arguments;
    const auto result = table_of(file_bytes(table));
    ASSERT_EQ(result.size(), 1u);
    const auto same_bits = [&](const std::string& eval_column, const std::string& file_column) {
      const double expected = value(file_column, r);
      const double got = number(result[0].at(eval_column));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(expected))
          << variant.name << " row " << r << " " << file_column << ": eval " << got << ", file "
          << expected;
    };
    const std::string q_w = variant.linf ? "q_w_linf_" : "q_w_";
    same_bits(q_w + "0", q_w + "D1");
    same_bits(q_w + "1", q_w + "D4");
    same_bits(q_w + "2", q_w + "R2");
    const std::string infix = variant.linf ? "_linf_" : "_";
    for (const char* measure : {"q_w_worst", "resisted_fraction", "tws_scale"})
      same_bits(measure + infix + "0", measure + infix + "pairs");
    EXPECT_EQ(result[0].at("force_closure") == "1",
              static_cast<bool>(rows.values<bool>(col("force_closure"))[r]));
    if (variant.linf) {
      same_bits("q_eps_linf", "q_eps_linf");
      EXPECT_EQ(result[0].count("n_facets"), 0u);
    } else {
      same_bits("q_eps", "q_eps");
      same_bits("q_eps_signed", "q_eps_signed");
      EXPECT_EQ(std::stoi(result[0].at("n_facets")), rows.values<std::int32_t>(col("n_facets"))[r]);
    }
    ++rebuilt;
  }
  EXPECT_GE(rebuilt, 4) << "too few rows with status ok to test";
}

INSTANTIATE_TEST_SUITE_P(
    Models, ProvenanceRebuild,
    ::testing::Values(
        Variant{"pcwf_6d", "[contact]\nmodel = \"pcwf\"\nedges = 6\n", "[space]\nkind = \"6d\"\n"},
        Variant{"sfc_projection",
                "[contact]\nmodel = \"sfc\"\ntorsion_length = 4.5\nsampling = \"graspit\"\n",
                "[space]\nkind = \"projection\"\n"},
        Variant{"pcwf_slice", "", "[space]\nkind = \"slice\"\nfixed_values = [0, 0, -0.5]\n"},
        Variant{"fixed_sets_projection", "", "[space]\nkind = \"projection\"\n", false},
        Variant{"linf_pcwf_6d", "[contact]\nmodel = \"pcwf\"\nedges = 6\n",
                "[space]\nkind = \"6d\"\n", true, true},
        Variant{"linf_sfc_slice", "[contact]\nmodel = \"sfc\"\ntorsion_length = 4.5\n",
                "[space]\nkind = \"slice\"\nfixed_values = [0, 0, -0.5]\n", true, true}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace gwsweep::cli_test
