// End to end: `run --shard K/N`, `merge`, and `summarize` / `analyze` on a list of shards, through
// the gwsweep program: the merge is the single run's file byte for byte, reading the shards gives
// what reading the merged file gives, and every misuse is one clear line with the usage status.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/cli_test_support.hpp"

namespace gwsweep::cli_test {
namespace {

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kTripodStudy = kSource + "/examples/studies/reference_tripod_study.toml";
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";
const std::string kTrials = kSource + "/examples/trials/tiny_trials.csv";

class ShardCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Runs `study` whole into single.parquet and as `n` shards (last first) into sK.parquet; returns
  // the shard paths, quoted and joined for a command line.
  std::string run_whole_and_shards(const std::string& study, int n) {
    const std::string common = " --quiet --row-group-rows 100";
    EXPECT_EQ(
        run("run " + quoted(study) + common + " --out " + quoted(path("single.parquet"))).status,
        0);
    std::string shards;
    for (int k = n; k >= 1; --k) {
      const std::string out = path("s" + std::to_string(k) + ".parquet");
      const Result r = run("run " + quoted(study) + common + " --shard " + std::to_string(k) + "/" +
                           std::to_string(n) + " --out " + quoted(out));
      EXPECT_EQ(r.status, 0) << r.err;
      shards += " " + quoted(out);
    }
    return shards;
  }

  // The output of a command without its first line (which names the source file or files).
  static std::string without_first_line(const std::string& text) {
    return text.substr(text.find('\n') + 1);
  }
};

TEST_F(ShardCli, MergeIsTheSingleRunAndSummarizeReadsTheShardsAsIt) {
  const std::string shards = run_whole_and_shards(kTripodStudy, 3);
  const Result merged = run("merge" + shards + " --out " + quoted(path("merged.parquet")));
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(merged.out, "");
  EXPECT_EQ(merged.err, "gwsweep: merged 3 shards (8000 rows, 80 row groups) into " +
                            path("merged.parquet") + "\n");
  EXPECT_EQ(file_bytes(path("merged.parquet")), file_bytes(path("single.parquet")));

  const std::string options = " --resamples 500 --by grid_point";
  const Result of_shards = run("summarize" + shards + options);
  const Result of_single = run("summarize " + quoted(path("single.parquet")) + options);
  ASSERT_EQ(of_shards.status, 0) << of_shards.err;
  ASSERT_EQ(of_single.status, 0) << of_single.err;
  EXPECT_EQ(without_first_line(of_shards.out), without_first_line(of_single.out));
  // The source is named as the shards, in shard order.
  EXPECT_EQ(of_shards.out.substr(0, of_shards.out.find(':')),
            path("s1.parquet") + " + " + path("s2.parquet") + " + " + path("s3.parquet"));

  // One shard alone is read as it is, with a note that it is not the whole study.
  const Result one = run("summarize " + quoted(path("s2.parquet")) + options);
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.err, "gwsweep: note: " + path("s2.parquet") +
                         " is shard 2/3 only (samples 2600-5300 of 8000); give all its shards "
                         "for the whole study\n");
}

TEST_F(ShardCli, AnalyzeReadsTheShardsAsTheSingleRun) {
  const std::string study = write(
      "trials.toml", "seed = 3\nobject = " + quoted(kApparatus) +
                         "\n[contact]\nmodel = \"sfc\"\ntorsion_length = 5.0\n"
                         "[space]\nkind = \"slice\"\n[grasp]\ntrials = " +
                         quoted(kTrials) + "\nreplicates = 20\n[perturb]\nmarker_sigma = 1\n" +
                         "[analysis]\nresamples = 500\npermutations = 500\n"
                         "[[analysis.compare]]\nname = \"random_vs_blocked\"\n"
                         "metric = \"q_w_applied\"\nfactor = \"condition\"\n"
                         "a = \"random\"\nb = \"blocked\"\n");
  const std::string shards = run_whole_and_shards(study, 2);
  const Result of_shards = run("analyze" + shards);
  const Result of_single = run("analyze " + quoted(path("single.parquet")));
  ASSERT_EQ(of_single.status, 0) << of_single.err;
  ASSERT_EQ(of_shards.status, 0) << of_shards.err;
  EXPECT_NE(of_single.out.find("random_vs_blocked"), std::string::npos) << of_single.out;
  EXPECT_EQ(without_first_line(of_shards.out), without_first_line(of_single.out));
}

TEST_F(ShardCli, MisuseIsOneLineWithTheUsageStatus) {
  const auto expect_usage = [&](const std::string& args, const std::string& message) {
    const Result r = run(args);
    EXPECT_EQ(r.status, kExitUsage) << args;
    EXPECT_EQ(r.err, "gwsweep: error: " + message + "\n") << args;
  };
  const std::string study = quoted(kTripodStudy);
  const std::string out = " --out " + quoted(path("x.parquet"));
  expect_usage("run " + study + " --shard 0/3" + out,
               "--shard: shard '0/3': K must be in [1, N] (shards are numbered from 1)");
  expect_usage("run " + study + " --shard 3" + out,
               "--shard: shard '3': must be K/N, e.g. 3/8 (the third of eight shards)");
  expect_usage("run " + study + " --shard 1/2",
               "--shard needs --out (each shard is its own file; gwsweep merge joins them)");
  EXPECT_FALSE(fs::exists(path("x.parquet")));

  const std::string shards = run_whole_and_shards(kTripodStudy, 2);
  expect_usage("merge" + shards + " --out " + quoted(path("s1.parquet")),
               "--out: " + path("s1.parquet") + " is also one of the shards");
  // A shard still running (or killed) is named as unfinished, with how to finish it.
  fs::rename(path("s2.parquet"), path("s2.parquet.partial"));
  const Result unfinished = run("merge" + shards + " --out " + quoted(path("m.parquet")));
  EXPECT_EQ(unfinished.status, kExitInputData);
  EXPECT_NE(unfinished.err.find(path("s2.parquet") + ": not there yet: its run is unfinished"),
            std::string::npos)
      << unfinished.err;
  EXPECT_FALSE(fs::exists(path("m.parquet")));
}

}  // namespace
}  // namespace gwsweep::cli_test
