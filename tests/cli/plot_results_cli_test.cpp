// `gwsweep plot gws --results`: rows of a result file (or of the shards of one run) drawn from
// the file alone. The drawn Q_eps and every Q_w are the row's stored values bit for bit; rows
// are picked by sample id or by trial (with --replicate / --grid-point); every wrong pick, an
// older file without provenance, a 6-D study without a drawable space and misused options are one
// clear line, with nothing written.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "parquet/parquet_reader.hpp"
#include "parquet/parquet_writer.hpp"
#include "tests/support/cli_test_support.hpp"
#include "tests/support/json_value.hpp"

namespace gwsweep::cli_test {
namespace {

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";

// A study of trials in the paper's slice: 8 trials x 2 replicates x 4 grid points = 64 rows.
std::string trials_study() {
  return "seed = 3\nobject = \"" + kApparatus +
         "\"\n[contact]\nmodel = \"sfc\"\ntorsion_length = 5.0\n[space]\nkind = \"slice\"\n"
         "[grasp]\ntrials = \"" +
         kSource +
         "/examples/trials/tiny_trials.csv\"\nreplicates = 2\n"
         "[sweep]\nmu = [0.4, 0.6]\nmarker_sigma = [0, 2]\n";
}

// Markers in 6-D space with a disturbance drawn per sample (random bins).
std::string markers_6d_study(const std::string& thumb = "[-41.35, 0, -15.05]",
                             const std::string& sigma = "1.0") {
  return "seed = 5\nobject = \"" + kApparatus +
         "\"\nsamples_per_point = 6\n[grasp]\nmarkers = [{finger = \"thumb\", position = " + thumb +
         "},\n  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
         "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
         "[disturbances]\nnames = [\"D1\"]\n[disturbances.random.R2]\nsites = [\"bin0\", "
         "\"bin3\", \"bin5\"]\ncount = 2\nmass_g = 100\n[perturb]\nmarker_sigma = " +
         sigma + "\n";
}

test::JsonValue page_data(const std::string& page_path) {
  const std::string page = file_bytes(page_path);
  const std::string open = "<script type=\"application/json\" id=\"gwsweep-data\">";
  const std::size_t start = page.find(open);
  EXPECT_NE(start, std::string::npos);
  const std::size_t end = page.find("</script>", start);
  return test::parse_json(page.substr(start + open.size(), end - start - open.size()));
}

std::string shortest(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

class PlotResultsCli : public TempDirTest {
 protected:
  std::string run_study(const std::string& name, const std::string& text,
                        const std::string& extra = "") {
    const std::string study = write(name + ".toml", text);
    const std::string out = (dir_ / (name + ".parquet")).string();
    const Result r = run_gwsweep("run " + quoted(study) + " --out " + quoted(out) + extra, dir_);
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  }

  // The row of `sample` in `file`: column name -> value, doubles only (and the ids as text).
  std::map<std::string, double> stored_row(const std::string& file, std::int64_t sample) {
    ParquetReader reader(file);
    const TableSchema& schema = reader.schema();
    const RowBatch rows = reader.read_all();
    std::map<std::string, double> out;
    const auto& samples = rows.values<std::int64_t>(0);
    for (std::size_t r = 0; r < samples.size(); ++r) {
      if (samples[r] != sample) continue;
      for (std::size_t c = 0; c < schema.size(); ++c)
        if (schema[c].type == PhysicalType::float64)
          out[schema[c].name] = rows.values<double>(c)[r];
      return out;
    }
    ADD_FAILURE() << "no sample " << sample;
    return out;
  }

  // `plot gws ARGS` must fail with `status` and one stderr line matching `message`, writing
  // nothing.
  void expect_failure(const std::string& args, int status, const std::string& message) {
    const std::string page = (dir_ / "fail.html").string();
    const Result r = run_gwsweep("plot gws " + args + " --out " + quoted(page), dir_);
    EXPECT_EQ(r.status, status) << r.err;
    const std::vector<std::string> lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_TRUE(std::regex_match(lines[0], std::regex("gwsweep: error: " + message)))
        << lines[0] << "\n  does not match: " << message;
    EXPECT_FALSE(fs::exists(page));
  }
};

TEST_F(PlotResultsCli, DrawnValuesAreTheStoredOnesBitForBit) {
  const std::string file = run_study("trials", trials_study());
  const std::string page = (dir_ / "rows.html").string();
  const std::string svg = (dir_ / "rows.svg").string();
  const Result r =
      run_gwsweep("plot gws --results " + quoted(file) + " --sample 5 --sample 50 --out " +
                      quoted(page) + " --svg " + quoted(svg),
                  dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const test::JsonValue data = page_data(page);
  EXPECT_EQ(data["title"].as_string(), "gwsweep plot gws: " + file);
  ASSERT_EQ(data["grasps"].size(), 2u);
  const std::int64_t samples[2] = {5, 50};
  for (std::size_t g = 0; g < 2; ++g) {
    const test::JsonValue& grasp = data["grasps"][g];
    const std::map<std::string, double> row = stored_row(file, samples[g]);
    // The title names the file, the sample, the trial and replicate, and the grid point.
    EXPECT_TRUE(std::regex_match(
        grasp["grasp"].as_string(),
        std::regex(literal(file) + ": sample " + std::to_string(samples[g]) +
                   " \\(trial \\S+, replicate [01]\\), grid point " + (g == 0 ? "0" : "3"))))
        << grasp["grasp"].as_string();
    EXPECT_EQ(grasp["space"].as_string(), "slice");
    EXPECT_TRUE(same_bits(grasp["qEps"].as_double(), row.at("q_eps")))
        << grasp["qEps"].text << " vs " << row.at("q_eps");
    EXPECT_TRUE(same_bits(grasp["qEpsSigned"].as_double(), row.at("q_eps_signed")));
    ASSERT_EQ(grasp["disturbances"].size(), 4u);  // D1..D4 of the apparatus
    for (const test::JsonValue& d : grasp["disturbances"].items)
      EXPECT_TRUE(same_bits(d["qW"].as_double(), row.at("q_w_" + d["name"].as_string())))
          << d["name"].as_string() << ": " << d["qW"].text;
    EXPECT_EQ(grasp["note"].as_string(), "Q_eps and every Q_w equal the values stored in the file");
  }
  const std::string picture = file_bytes(svg);
  EXPECT_EQ(std::count(picture.begin(), picture.end(), '\n') > 0, true);
  std::size_t panels = 0;
  for (std::size_t at = picture.find("class=\"gws-panel\""); at != std::string::npos;
       at = picture.find("class=\"gws-panel\"", at + 1))
    ++panels;
  EXPECT_EQ(panels, 2u);
}

TEST_F(PlotResultsCli, ATrialIsPickedByReplicateAndGridPoint) {
  const std::string file = run_study("trials", trials_study());
  ParquetReader reader(file);
  const RowBatch rows = reader.read_all();
  const std::string trial = rows.values<std::string>(2)[0];  // sample, grid_point, trial, ...
  const std::string page = (dir_ / "trial.html").string();
  const Result r = run_gwsweep("plot gws --results " + quoted(file) + " --trial " + quoted(trial) +
                                   " --replicate 1 --grid-point 2 --out " + quoted(page),
                               dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const test::JsonValue data = page_data(page);
  ASSERT_EQ(data["grasps"].size(), 1u);
  EXPECT_TRUE(std::regex_match(data["grasps"][0]["grasp"].as_string(),
                               std::regex(".*: sample [0-9]+ \\(trial " + literal(trial) +
                                          ", replicate 1\\), grid point 2")))
      << data["grasps"][0]["grasp"].as_string();
}

TEST_F(PlotResultsCli, TheShardsOfARunDrawAsTheWholeFile) {
  const std::string whole = run_study("whole", trials_study());
  const std::string study = (dir_ / "whole.toml").string();
  std::vector<std::string> shards;
  for (int k = 1; k <= 2; ++k) {
    shards.push_back((dir_ / ("shard" + std::to_string(k) + ".parquet")).string());
    const Result r =
        run_gwsweep("run " + quoted(study) + " --shard " + std::to_string(k) +
                        "/2 --row-group-rows 16 --out " + cli_test::quoted(shards.back()),
                    dir_);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto grasp_of = [&](const std::string& results, const std::string& name) {
    const std::string page = (dir_ / (name + ".html")).string();
    const Result r =
        run_gwsweep("plot gws --results " + results + " --sample 60 --out " + quoted(page), dir_);
    EXPECT_EQ(r.status, 0) << r.err;
    return page_data(page)["grasps"][0];
  };
  const test::JsonValue a = grasp_of(quoted(whole), "a");
  const test::JsonValue b =
      grasp_of(cli_test::quoted(shards[1]) + " " + cli_test::quoted(shards[0]), "b");
  EXPECT_EQ(a["qEps"].text, b["qEps"].text);
  ASSERT_EQ(a["vertices"].size(), b["vertices"].size());
  for (std::size_t i = 0; i < a["vertices"].size(); ++i)
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_EQ(a["vertices"][i][c].text, b["vertices"][i][c].text);
  EXPECT_NE(b["grasp"].as_string().find(" + "), std::string::npos) << b["grasp"].as_string();
}

TEST_F(PlotResultsCli, ASixDStudyIsDrawnInAChosenSpaceWithTheFilesValuesBeside) {
  const std::string file = run_study("m6d", markers_6d_study());
  expect_failure("--results " + quoted(file) + " --sample 2", kExitInputData,
                 literal(file) +
                     ": its rows were evaluated in 6d space, which cannot be drawn: "
                     "give --space slice .*");
  const std::string page = (dir_ / "m6d.html").string();
  const Result r = run_gwsweep(
      "plot gws --results " + quoted(file) + " --sample 2 --space slice --out " + quoted(page),
      dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const test::JsonValue grasp = page_data(page)["grasps"][0];
  EXPECT_EQ(grasp["space"].as_string(), "slice");
  const std::map<std::string, double> row = stored_row(file, 2);
  EXPECT_TRUE(std::regex_match(
      grasp["note"].as_string(),
      std::regex("drawn in slice space; the file's \\(6d\\) values: q_eps = [0-9.e-]+, q_w_D1 = "
                 "\\S+, q_w_R2 = \\S+")))
      << grasp["note"].as_string();
  EXPECT_NE(grasp["note"].as_string().find("q_eps = " + shortest(row.at("q_eps"))),
            std::string::npos);
}

// An L-infinity study's rows are drawn as their L1 GWS (the picture's body), with the file's
// L-infinity values listed beside it, not compared with the L1 ones.
TEST_F(PlotResultsCli, AnLinfStudyIsDrawnAsItsL1GwsWithTheFilesValuesBeside) {
  const std::string file = run_study("linf", markers_6d_study() +
                                                 "[space]\nkind = \"projection\"\n"
                                                 "[metrics]\nnorm = \"linf\"\n");
  const std::string page = (dir_ / "linf.html").string();
  const Result r =
      run_gwsweep("plot gws --results " + quoted(file) + " --sample 1 --out " + quoted(page), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const test::JsonValue grasp = page_data(page)["grasps"][0];
  const std::map<std::string, double> row = stored_row(file, 1);
  EXPECT_EQ(grasp["note"].as_string(),
            "drawn: the L1 GWS in projection space; the file's values are of the L-infinity "
            "norm: q_eps_linf = " +
                shortest(row.at("q_eps_linf")) +
                ", q_w_linf_D1 = " + shortest(row.at("q_w_linf_D1")) +
                ", q_w_linf_R2 = " + shortest(row.at("q_w_linf_R2")));
}

TEST_F(PlotResultsCli, WrongPicksAreOneClearLine) {
  const std::string file = run_study("trials", trials_study());
  const std::string q = quoted(file);
  const std::string f = literal(file);
  expect_failure(
      "--results " + q + " --sample 64", kExitInputData,
      "--sample 64: no such sample in " + f + " \\(its 64 rows hold samples 0\\.\\.63\\)");
  expect_failure("--results " + q + " --trial nope", kExitInputData,
                 "--trial 'nope': no such trial in " + f + " \\(it has 8 trials: .*, \\.\\.\\.\\)");
  ParquetReader reader(file);
  const std::string trial = reader.read_all().values<std::string>(2)[0];
  expect_failure("--results " + q + " --trial " + quoted(trial), kExitInputData,
                 "--trial '" + literal(trial) + "' is ambiguous: 8 rows of " + f +
                     " match \\(4 grid point\\(s\\) x 2 replicate\\(s\\)\\): add --grid-point G "
                     "\\(one of 0\\.\\.3\\) and --replicate R \\(one of 0, 1\\)");
  expect_failure("--results " + q + " --trial " + quoted(trial) + " --grid-point 1", kExitInputData,
                 "--trial '" + literal(trial) + "' is ambiguous: 2 rows of " + f +
                     " match \\(1 grid point\\(s\\) x 2 replicate\\(s\\)\\): add --replicate R "
                     "\\(one of 0, 1\\)");
  expect_failure("--results " + q + " --trial " + quoted(trial) + " --grid-point 7 --replicate 0",
                 kExitInputData,
                 "--trial '" + literal(trial) + "' --grid-point 7: no such row in " + f +
                     " \\(the trial's grid points: 0\\.\\.3\\)");
  const std::string markers = run_study("m6d", markers_6d_study());
  expect_failure("--results " + quoted(markers) + " --trial a --space slice", kExitInputData,
                 "--trial: " + literal(markers) +
                     " is not a study of trials \\(no trial and replicate columns\\): pick its "
                     "rows with --sample N");
}

TEST_F(PlotResultsCli, RowsThatCannotBeDrawnAreOneClearLine) {
  const std::string file = run_study("trials", trials_study());
  // An older file: the same rows without the recorded evaluation settings.
  ParquetReader reader(file);
  std::vector<KeyValue> metadata;
  for (const KeyValue& kv : reader.key_value_metadata())
    if (kv.key != "gwsweep.eval_arguments" && !kv.key.starts_with("gwsweep.unit.") &&
        !kv.key.starts_with("gwsweep.description."))
      metadata.push_back(kv);
  const std::string old = (dir_ / "old.parquet").string();
  {
    ParquetWriter writer;
    writer.open(old, reader.schema(), {}, metadata);
    writer.append(reader.read_all());
    writer.close();
  }
  expect_failure("--results " + quoted(old) + " --sample 1", kExitInputData,
                 literal(old) +
                     ": no gwsweep.eval_arguments in its metadata \\(the evaluation settings\\) "
                     "\\(a file written by an older gwsweep, .*\\)");
  // A marker at the sphere's centre does not project: the row has no grasp.
  const std::string failed = run_study("failed", markers_6d_study("[0, 0, 0]", "0"));
  expect_failure("--results " + quoted(failed) + " --sample 0 --space slice", kExitInputData,
                 literal(failed) + ": sample 0, grid point 0 has status 'projection_failed': .*");
}

TEST_F(PlotResultsCli, OptionsThatTheFileReplacesAreRefused) {
  const std::string file = run_study("trials", trials_study());
  const std::string q = quoted(file);
  expect_failure("--results " + q + " --sample 1 --model pcwf", kExitUsage,
                 "--model cannot be combined with --results: the result file records .*");
  expect_failure("--results " + q + " --sample 1 --disturbance 0,0,-1,0,0,0", kExitUsage,
                 "--disturbance cannot be combined with --results: .*");
  expect_failure("--results " + q, kExitUsage,
                 "--results needs --sample N or --trial ID \\(the rows to draw\\)");
  expect_failure("--results " + q + " --sample 1 --replicate 0", kExitUsage,
                 "--replicate applies only to --trial .*");
  expect_failure("--results " + q + " --sample -1", kExitUsage,
                 "--sample: '-1' is not a non-negative integer");
  expect_failure("--results " + q + " --sample 1 --space 6d", kExitUsage,
                 "--space 6d cannot be drawn: .*");
  expect_failure(
      quoted(kSource + "/examples/grasps/tripod_sphere.csv") + " --torque-scale 40 --sample 1",
      kExitUsage, "--sample picks rows of a result file: it needs --results FILE");
}

}  // namespace
}  // namespace gwsweep::cli_test
