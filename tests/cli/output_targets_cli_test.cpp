// End to end: what `--out` names is never destroyed. Regular files are replaced atomically;
// character devices, FIFOs and "-" are written straight; symlinks are followed (the link stays);
// a directory or a missing directory is refused before any work, for eval, run and summarize.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gwsweep::cli_test;

const std::string kGrasps = std::string(GWSWEEP_SOURCE_DIR) + "/examples/grasps/tripod_sphere.csv";
const std::string kEvalArgs = "eval " + quoted(kGrasps) + " --torque-scale 40";
const std::string kObject =
    std::string(GWSWEEP_SOURCE_DIR) + "/examples/objects/reference_apparatus.toml";

class OutputTargetsCli : public TempDirTest {
 protected:
  Result run(const std::string& args) { return run_gwsweep(args, dir_); }

  // A small study (2 grid points x 20 samples) of the bundled apparatus.
  std::string small_study() {
    return write("small.toml",
                 "seed = 7\nobject = " + quoted(kObject) +
                     "\nsamples_per_point = 20\n"
                     "[contact]\nmodel = \"pcwf\"\nedges = 8\n"
                     "[space]\nkind = \"projection\"\n"
                     "[grasp]\nmarkers = [\n"
                     "  {finger = \"thumb\",  position = [-41.35, 0.0, -15.05]},\n"
                     "  {finger = \"index\",  position = [20.67, 35.81, -15.05]},\n"
                     "  {finger = \"middle\", position = [20.67, -35.81, -15.05]},\n]\n"
                     "[disturbances]\nnames = [\"D1\"]\n"
                     "[sweep]\nmu = [0.5, 1.0]\n");
  }

  static bool is_character_device(const std::string& path) {
    struct stat info {};
    return ::lstat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
  }
  std::size_t entries() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++n;
    return n;
  }
};

TEST_F(OutputTargetsCli, EvalToDevNullLeavesTheDevice) {
  const Result r = run(kEvalArgs + " --out /dev/null");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(is_character_device("/dev/null")) << "/dev/null was replaced by a regular file";
}

TEST_F(OutputTargetsCli, EvalThroughASymlinkWritesItsTargetAndKeepsTheLink) {
  const Result expected = run(kEvalArgs);
  ASSERT_EQ(expected.status, 0) << expected.err;
  write("target.csv", "old\n");
  fs::create_symlink("target.csv", dir_ / "link.csv");
  const Result r = run(kEvalArgs + " --out " + quoted((dir_ / "link.csv").string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
  EXPECT_EQ(file_bytes(dir_ / "target.csv"), expected.out);
}

TEST_F(OutputTargetsCli, EvalIntoADirectoryIsRefusedAndLeavesIt) {
  fs::create_directory(dir_ / "results");
  const std::string out = (dir_ / "results").string();
  const Result r = run(kEvalArgs + " --out " + quoted(out));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_EQ(r.err, "gwsweep: error: " + out + ": cannot write: it is a directory\n");
  EXPECT_TRUE(fs::is_directory(dir_ / "results"));
  EXPECT_TRUE(fs::is_empty(dir_ / "results"));
}

TEST_F(OutputTargetsCli, RunToStandardOutputStreamsTheSameParquetFile) {
  const std::string study = small_study();
  const std::string file = (dir_ / "file.parquet").string();
  ASSERT_EQ(run("run " + quoted(study) + " --quiet --out " + quoted(file)).status, 0);
  const std::string streamed = (dir_ / "streamed.parquet").string();
  // `--out -`: the Parquet bytes go to standard output, and no file named "-" appears.
  const Result r = run("run " + quoted(study) + " --quiet --out -");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "-"));
  EXPECT_FALSE(fs::exists("-"));
  EXPECT_EQ(r.out, file_bytes(file)) << "the streamed file differs from the regular one";
}

TEST_F(OutputTargetsCli, RunToDevNullLeavesTheDeviceAndNoCheckpoint) {
  const Result r = run("run " + quoted(small_study()) + " --quiet --out /dev/null");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(is_character_device("/dev/null"));
  EXPECT_FALSE(fs::exists("/dev/null.partial"));
  EXPECT_FALSE(fs::exists("/dev/null.partial.checkpoint"));
}

TEST_F(OutputTargetsCli, ResumeOfAStreamIsRefused) {
  const Result r = run("run " + quoted(small_study()) + " --quiet --out /dev/null --resume");
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_EQ(r.err,
            "gwsweep: error: /dev/null: --resume needs a regular output file (a stream "
            "cannot be resumed)\n");
}

TEST_F(OutputTargetsCli, RunIntoADirectoryFailsBeforeAnyWork) {
  const std::string study = small_study();
  fs::create_directory(dir_ / "out.parquet");
  const std::string out = (dir_ / "out.parquet").string();
  const std::size_t before = entries();
  const Result r = run("run " + quoted(study) + " --quiet --out " + quoted(out));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_EQ(r.err, "gwsweep: error: " + out + ": cannot write: it is a directory\n");
  EXPECT_EQ(entries(), before) << "no partial or checkpoint file may be created";
}

TEST_F(OutputTargetsCli, RunIntoAMissingDirectoryFailsBeforeAnyWork) {
  const std::string out = (dir_ / "missing" / "out.parquet").string();
  const Result r = run("run " + quoted(small_study()) + " --quiet --out " + quoted(out));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_NE(r.err.find(": cannot write: its directory"), std::string::npos) << r.err;
}

TEST_F(OutputTargetsCli, SummarizeToDevNullAndThroughASymlink) {
  const std::string results = (dir_ / "r.parquet").string();
  ASSERT_EQ(run("run " + quoted(small_study()) + " --quiet --out " + quoted(results)).status, 0);
  const std::string summarize = "summarize " + quoted(results) +
                                " --by grid_mu --metrics q_eps "
                                "--resamples 200";
  Result r = run(summarize + " --out /dev/null");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(is_character_device("/dev/null"));

  fs::create_symlink("real.csv", dir_ / "link.csv");
  r = run(summarize + " --out " + quoted((dir_ / "link.csv").string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
  EXPECT_NE(file_bytes(dir_ / "real.csv").find("grid_mu"), std::string::npos);
}

TEST_F(OutputTargetsCli, SummarizeIntoADirectoryFailsBeforeReadingTheInput) {
  fs::create_directory(dir_ / "s.csv");
  const std::string out = (dir_ / "s.csv").string();
  // The input does not even exist: the output is checked first.
  const Result r =
      run("summarize " + quoted((dir_ / "none.parquet").string()) + " --out " + quoted(out));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_EQ(r.err, "gwsweep: error: " + out + ": cannot write: it is a directory\n");
}

// Hardening item 7: when the comparison table cannot be written, no output at all appears.
TEST_F(OutputTargetsCli, SummarizeWritesNoTableWhenTheComparisonCannotBeWritten) {
  const std::string results = (dir_ / "r.parquet").string();
  ASSERT_EQ(run("run " + quoted(small_study()) + " --quiet --out " + quoted(results)).status, 0);
  fs::create_directory(dir_ / "cmp.compare.csv");
  const Result r = run("summarize " + quoted(results) +
                       " --metrics q_eps --resamples 200 "
                       "--compare grid_mu=0.5,1 --out " +
                       quoted((dir_ / "cmp.csv").string()));
  EXPECT_EQ(r.status, kExitInputData);
  EXPECT_NE(r.err.find("cmp.compare.csv: cannot write: it is a directory"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "cmp.csv"));
}

// Hardening item 9: an unfinished run's file is named as such, with how to finish it.
TEST_F(OutputTargetsCli, AnUnfinishedRunIsNamedAsSuch) {
  const std::string results = (dir_ / "r.parquet").string();
  write("r.parquet.partial", "PAR1 half a row group");
  for (const std::string& command : {std::string("summarize"), std::string("analyze")}) {
    Result r = run(command + " " + quoted(results + ".partial"));
    EXPECT_EQ(r.status, kExitInputData);
    EXPECT_NE(
        r.err.find("an unfinished run (no footer yet); finish it with: gwsweep run STUDY.toml "
                   "--out " +
                   results + " --resume"),
        std::string::npos)
        << r.err;
    r = run(command + " " + quoted(results));
    EXPECT_EQ(r.status, kExitInputData);
    EXPECT_NE(r.err.find("its run is unfinished"), std::string::npos) << r.err;
  }
}

}  // namespace
