// Study files at the edges of double (hardening items 10 and 11): every number beyond the
// documented limits (docs/input-limits.md) is refused at parse time with the file, line and key,
// and the study file itself is opened through the shared input helper.

#include <gtest/gtest.h>

#include <string>

#include "engine/formats/input_error.hpp"
#include "jobs/study_spec.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/study_text.hpp"

namespace gwsweep {
namespace {

const std::string& kObject = testing_support::reference_object_path();

std::string study_text(const std::string& top = "", const std::string& extra = "") {
  return testing_support::minimal_study_text(top, extra, /*with_disturbances=*/false);
}

std::string error_of(const std::string& text) { return testing_support::study_error_of(text); }

TEST(StudySpecLimits, AValidStudyParses) { EXPECT_EQ(error_of(study_text()), ""); }

TEST(StudySpecLimits, HugeMarkerSigmaIsRefusedAtParseTime) {
  // 1e308 used to pass and the run died later on a NaN column.
  EXPECT_EQ(error_of(study_text("", "[perturb]\nmarker_sigma = 1e308\n")),
            "study.toml:9: field 'perturb.marker_sigma': must be in [0, 1e+06], got 1e+308 "
            "(docs/input-limits.md)");
  EXPECT_EQ(error_of(study_text("", "[sweep]\nmarker_sigma = [0, 1e7]\n")),
            "study.toml:9: field 'sweep.marker_sigma[1]': must be in [0, 1e+06], got 1e+07 "
            "(docs/input-limits.md)");
  EXPECT_EQ(error_of(study_text("", "[perturb]\nmarker_sigma = 1e6\n")), "");
}

TEST(StudySpecLimits, MuBeyondItsLimitIsRefusedInEveryForm) {
  EXPECT_EQ(error_of(study_text("", "[sweep]\nmu = [0.5, 1e154]\n")),
            "study.toml:9: field 'sweep.mu[1]': must be in [0, 1000], got 1e+154 "
            "(docs/input-limits.md)");
  EXPECT_EQ(error_of(study_text("", "[perturb]\nmu = 2e3\n")),
            "study.toml:9: field 'perturb.mu': must be in [0, 1000], got 2000 "
            "(docs/input-limits.md)");
  EXPECT_NE(error_of(study_text("", "[perturb]\nmu = {dist = \"uniform\", lo = 0, hi = 1e300}\n"))
                .find("field 'perturb.mu.hi': must be in [0, 1000]"),
            std::string::npos);
  EXPECT_NE(error_of(study_text("",
                                "[perturb]\nmu = {dist = \"lognormal\", log_mean = 400, "
                                "log_sd = 1}\n"))
                .find("field 'perturb.mu.log_mean': must be in [-50, 6.90776]"),
            std::string::npos);
  EXPECT_NE(error_of(study_text("",
                                "[perturb]\nmu = {dist = \"lognormal\", log_mean = 0, "
                                "log_sd = 30}\n"))
                .find("field 'perturb.mu.log_sd': must be in [0, 3]"),
            std::string::npos);
  EXPECT_EQ(error_of(study_text("", "[sweep]\nmu = [0, 1000]\n")), "");
}

TEST(StudySpecLimits, FarFingerPositionsAndHugeTorsionAreRefused) {
  EXPECT_NE(error_of("seed = 7\nobject = \"" + kObject +
                     "\"\nsamples_per_point = 10\n[grasp]\nmarkers = [{finger = \"thumb\", "
                     "position = [1e200, 0, 0]}]\n")
                .find("study.toml:5: field 'grasp.markers[0].position[0]': must be in [-1e+06, "
                      "1e+06], got 1e+200"),
            std::string::npos);
  EXPECT_NE(error_of(study_text("[contact]\nmodel = \"sfc\"\ntorsion_length = 1e300\n"))
                .find("field 'contact.torsion_length': must be in [0, 1e+06]"),
            std::string::npos);
}

TEST(StudySpecLimits, MoreThan64FingersAreRefused) {
  std::string markers;
  for (int i = 0; i < 65; ++i)
    markers += std::string(i ? ", " : "") + "{finger = \"f" + std::to_string(i) +
               "\", position = [40, 0, 0]}";
  EXPECT_EQ(error_of("seed = 7\nobject = \"" + kObject +
                     "\"\nsamples_per_point = 10\n[grasp]\nmarkers = [" + markers + "]\n"),
            "study.toml:5: field 'grasp.markers': lists 65 fingers, more than 64 (the most "
            "contacts a grasp may have)");
}

TEST(StudySpecLimits, ADirectoryAsStudyOrTrialsFileIsNamedAsOne) {
  testing_support::TempDir dir;
  try {
    load_study_spec(dir.path());
    ADD_FAILURE() << "a directory was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.path().string() + ": cannot open study file: it is a directory, not a file");
  }
  std::filesystem::create_directory(dir.file("trials.csv"));
  const std::string study =
      "seed = 7\nobject = \"" + kObject + "\"\n[grasp]\ntrials = \"trials.csv\"\n";
  try {
    parse_study_spec(study, dir.file("study.toml"));
    ADD_FAILURE() << "a directory was accepted as the trials file";
  } catch (const InputError& e) {
    // Named at the study's line that names it.
    EXPECT_EQ(std::string(e.what()), dir.file("study.toml").string() +
                                         ":4: field 'grasp.trials': it is a directory, not a "
                                         "file: " +
                                         dir.file("trials.csv").string());
  }
}

}  // namespace
}  // namespace gwsweep
