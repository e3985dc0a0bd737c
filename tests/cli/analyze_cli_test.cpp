// End to end: studies of trials (`[grasp] trials`) and `gwsweep analyze`. A deterministic study
// of trials gives exactly `eval --trials`' numbers; files and analyses are the same on 1 and 2
// threads; bad studies and analyses are clear errors before any work.

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "parquet/parquet_reader.hpp"
#include "tests/support/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep::cli_test;

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";
const std::string kTrials = kSource + "/examples/trials/tiny_trials.csv";

constexpr const char* kAnalyses =
    "[analysis]\nresamples = 1000\npermutations = 1000\n"
    "[[analysis.spread]]\nname = \"spread\"\nby = [\"subject\"]\n"
    "[[analysis.compare]]\nname = \"random_vs_blocked\"\nmetric = \"q_w_applied\"\n"
    "factor = \"condition\"\na = \"random\"\nb = \"blocked\"\n";

class AnalyzeCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }

  std::string study(const std::string& grasp_extra, const std::string& rest) {
    return write("study.toml", "seed = 3\nobject = " + quoted(kApparatus) +
                                   "\n[contact]\nmodel = \"sfc\"\ntorsion_length = 5.0\n"
                                   "[space]\nkind = \"slice\"\n[grasp]\ntrials = " +
                                   quoted(kTrials) + "\n" + grasp_extra + rest);
  }

  // Column `name` of a Parquet file as doubles, or as text for a string column.
  static std::vector<double> doubles(const std::string& path, const std::string& name) {
    gwsweep::ParquetReader reader(path);
    const gwsweep::RowBatch rows = reader.read_all();
    for (std::size_t c = 0; c < reader.schema().size(); ++c)
      if (reader.schema()[c].name == name) return rows.values<double>(c);
    ADD_FAILURE() << "no column " << name;
    return {};
  }
  static std::vector<std::string> strings(const std::string& path, const std::string& name) {
    gwsweep::ParquetReader reader(path);
    const gwsweep::RowBatch rows = reader.read_all();
    for (std::size_t c = 0; c < reader.schema().size(); ++c)
      if (reader.schema()[c].name == name) return rows.values<std::string>(c);
    ADD_FAILURE() << "no column " << name;
    return {};
  }
};

TEST_F(AnalyzeCli, ADeterministicStudyOfTrialsIsEvalOfEveryTrial) {
  const std::string results = (dir_ / "r.parquet").string();
  const Result r = run("run " + quoted(study("", "")) + " --quiet --out " + quoted(results));
  ASSERT_EQ(r.status, 0) << r.err;
  const Result eval = run("eval --object " + quoted(kApparatus) + " --trials " + quoted(kTrials) +
                          " --model sfc --torsion-length 5 --space slice --disturbance D1");
  ASSERT_EQ(eval.status, 0) << eval.err;
  const auto table = table_of(eval.out);
  const std::vector<std::string> trial = strings(results, "trial");
  const std::vector<std::string> subject = strings(results, "subject");
  const std::vector<double> q_eps = doubles(results, "q_eps");
  const std::vector<double> q_w_d1 = doubles(results, "q_w_D1");
  const std::vector<double> applied = doubles(results, "q_w_applied");
  ASSERT_EQ(trial.size(), table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(trial[i], table[i].at("trial"));
    EXPECT_EQ(subject[i], table[i].at("subject"));
    // 17 significant digits read back exactly.
    EXPECT_EQ(q_eps[i], std::strtod(table[i].at("q_eps").c_str(), nullptr)) << trial[i];
    EXPECT_EQ(q_w_d1[i], std::strtod(table[i].at("q_w_D1").c_str(), nullptr)) << trial[i];
    EXPECT_EQ(applied[i], std::strtod(table[i].at("q_w_applied").c_str(), nullptr)) << trial[i];
  }
}

TEST_F(AnalyzeCli, FilesAndAnalysesAreTheSameOnOneAndTwoThreads) {
  const std::string s =
      study("replicates = 3\n",
            "[sweep]\nmu = [0.4, 0.6]\nmarker_sigma = [0, 2]\n" + std::string(kAnalyses));
  const std::string one = (dir_ / "one.parquet").string();
  const std::string two = (dir_ / "two.parquet").string();
  ASSERT_EQ(run("run " + quoted(s) + " --quiet --threads 1 --out " + quoted(one)).status, 0);
  ASSERT_EQ(run("run " + quoted(s) + " --quiet --threads 2 --out " + quoted(two)).status, 0);
  EXPECT_EQ(file_bytes(one), file_bytes(two));
  EXPECT_EQ(strings(one, "trial").size(), 4u * 8u * 3u);
  const Result a1 = run("analyze " + quoted(one) + " --threads 1 --out -");
  const Result a2 = run("analyze " + quoted(one) + " --threads 2 --out -");
  ASSERT_EQ(a1.status, 0) << a1.err;
  EXPECT_EQ(a1.out, a2.out);
  // One spread row per grid point and subject, one compare row per grid point.
  EXPECT_EQ(lines_of(a1.out).size(), 2u + 1u + 4u * 2u + 4u);
  const Result text = run("analyze " + quoted(one));
  EXPECT_NE(text.out.find("== random_vs_blocked: mean_resistance of q_w_applied"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("verdicts ('+' B > A"), std::string::npos);
}

TEST_F(AnalyzeCli, AnalysesCanComeFromAnotherFile) {
  const std::string results = (dir_ / "r.parquet").string();
  ASSERT_EQ(run("run " + quoted(study("", "")) + " --quiet --out " + quoted(results)).status, 0);
  Result r = run("analyze " + quoted(results));
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("no analyses"), std::string::npos) << r.err;
  const std::string analyses = write("a.toml", kAnalyses);
  const std::string csv = (dir_ / "a.csv").string();
  r = run("analyze " + quoted(results) + " --analyses " + quoted(analyses) + " --out " +
          quoted(csv));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(file_bytes(csv).find("random_vs_blocked,compare,0,all,q_w_applied"), std::string::npos)
      << file_bytes(csv);
}

TEST_F(AnalyzeCli, AnalysesNeedAStudyOfTrials) {
  const std::string plain =
      write("plain.toml", "seed = 1\nobject = " + quoted(kApparatus) +
                              "\nsamples_per_point = 4\n[grasp]\nmarkers = [{finger = \"thumb\", "
                              "position = [-44, 0, -5]}]\n");
  const std::string results = (dir_ / "plain.parquet").string();
  ASSERT_EQ(run("run " + quoted(plain) + " --quiet --out " + quoted(results)).status, 0);
  const Result r =
      run("analyze " + quoted(results) + " --analyses " + quoted(write("a.toml", kAnalyses)));
  EXPECT_EQ(r.status, kExitUsage);
  EXPECT_NE(r.err.find("no 'trial' column"), std::string::npos) << r.err;
  // A study that defines analyses without trials fails at once.
  const std::string both = write("both.toml", file_bytes(plain) + kAnalyses);
  const Result run_both = run("run " + quoted(both) + " --quiet --out " + quoted(results));
  EXPECT_EQ(run_both.status, kExitInputData);
  EXPECT_NE(run_both.err.find("field 'analysis': analyses need [grasp] trials"), std::string::npos)
      << run_both.err;
}

TEST_F(AnalyzeCli, BadStudiesOfTrialsAreErrorsBeforeAnyWork) {
  const std::string out = (dir_ / "x.parquet").string();
  const auto error_of = [&](const std::string& s) {
    const Result r = run("run " + quoted(s) + " --quiet --out " + quoted(out));
    EXPECT_EQ(r.status, kExitInputData);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".partial"));
    return r.err;
  };
  EXPECT_NE(error_of(write("s1.toml", "samples_per_point = 5\n" + file_bytes(study("", ""))))
                .find("field 'samples_per_point': not with [grasp] trials"),
            std::string::npos);
  EXPECT_NE(
      error_of(study("applied = \"hand\"\n", "")).find("field 'grasp.applied': the trials file"),
      std::string::npos);
  EXPECT_NE(error_of(study("replicates = 0\n", "")).find("field 'grasp.replicates': must be >= 1"),
            std::string::npos);
  // A factor named like another output column (a finger's contact coordinate).
  std::string text = file_bytes(kTrials);
  text.replace(text.find(",disturbance\n"), 13, ",thumb_x\n");
  const std::string clash = write("clash.csv", text);
  const std::string s = write("s2.toml", "seed = 3\nobject = " + quoted(kApparatus) +
                                             "\n[grasp]\ntrials = " + quoted(clash) + "\n");
  EXPECT_NE(error_of(s).find("the factor column 'thumb_x'"), std::string::npos);
  EXPECT_NE(error_of(write("s3.toml", "seed = 3\nobject = " + quoted(kApparatus) +
                                          "\n[grasp]\ntrials = \"none.csv\"\n"))
                .find("field 'grasp.trials': no such file"),
            std::string::npos);
}

TEST_F(AnalyzeCli, AnUnwritableOutputIsRefusedBeforeReading) {
  fs::create_directory(dir_ / "out.csv");
  const Result r = run("analyze " + quoted((dir_ / "none.parquet").string()) + " --out " +
                       quoted((dir_ / "out.csv").string()));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_NE(r.err.find("it is a directory"), std::string::npos) << r.err;
}

}  // namespace
