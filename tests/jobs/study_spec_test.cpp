// Study file validation: every key is checked, errors name the key with file and line, and the
// bundled example loads; the sweep grid decodes first-axis-slowest.
#include "jobs/study_spec.hpp"
#include "stats/analysis_spec.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/formats/input_error.hpp"
#include "tests/support/study_text.hpp"

namespace gwsweep {
namespace {

const std::string& kObject = testing_support::reference_object_path();

std::string study_text(const std::string& top = "", const std::string& extra = "") {
  return testing_support::minimal_study_text(top, extra, /*with_disturbances=*/true);
}

std::string error_of(const std::string& text) { return testing_support::study_error_of(text); }

TEST(StudySpec, BundledExampleLoads) {
  const StudySpec spec = load_study_spec(std::string(GWSWEEP_SOURCE_DIR) +
                                         "/examples/studies/reference_tripod_study.toml");
  EXPECT_EQ(spec.fingers.size(), 3u);
  EXPECT_EQ(spec.disturbances.size(), 4u);
  EXPECT_EQ(spec.grid_points(), 16u);
  EXPECT_EQ(spec.total_samples(), 16u * 500u);
  EXPECT_EQ(spec.eval.model.kind, ContactModelKind::pcwf);
  EXPECT_EQ(spec.eval.space.kind, SpaceKind::full6d);
}

// The bundled study of the paper's whole design: 480 trials x 20 replicates x a 4 x 4 grid, the
// applied sets D1..D4, and its analyses (Tables 1-3, both readings of Table 2).
TEST(StudySpec, BundledTrialsStudiesLoad) {
  for (const char* name : {"reference_trials_study.toml", "reference_trials_projection.toml"}) {
    const std::string path = std::string(GWSWEEP_SOURCE_DIR) + "/examples/studies/" + name;
    const StudySpec spec = load_study_spec(path);
    ASSERT_TRUE(spec.trials.has_value()) << name;
    EXPECT_EQ(spec.trials->trials.size(), 480u);
    EXPECT_EQ(spec.trials->fingers, (std::vector<std::string>{"thumb", "index", "middle"}));
    EXPECT_EQ(spec.replicates, 20u);
    EXPECT_EQ(spec.samples_per_point, 480u * 20u);
    EXPECT_EQ(spec.total_samples(), 16u * 480u * 20u);
    EXPECT_EQ(spec.applied_factor, "disturbance");
    ASSERT_EQ(spec.disturbances.size(), 4u);
    EXPECT_EQ(spec.trial_applied.size(), 480u);
    EXPECT_EQ(spec.eval.model.kind, ContactModelKind::sfc);
  }
  const std::string study =
      std::string(GWSWEEP_SOURCE_DIR) + "/examples/studies/reference_trials_study.toml";
  const AnalysisSpec analyses = parse_analysis_spec(load_study_spec(study).text, study);
  EXPECT_EQ(analyses.spreads.size(), 1u);
  EXPECT_EQ(analyses.compares.size(), 6u);
}

TEST(StudySpec, DefaultsAndDistributions) {
  const StudySpec spec = parse_study_spec(
      study_text("[contact]\nmodel = \"sfc\"\npatch_radius = 7.5\n"
                 "[space]\nkind = \"projection\"\nfree = [\"fz\", \"tx\", \"ty\"]\n",
                 "[perturb]\nmarker_sigma = 1.5\nmass_rel_sd = 0.1\n"
                 "mu = {dist = \"uniform\", lo = 0.3, hi = 0.7}\n"
                 "[perturb.mu_per_finger]\n"
                 "thumb = {dist = \"truncated_normal\", mean = 0.5, sd = 0.1, lo = 0.2, hi = 0.9}\n"
                 "index = {dist = \"lognormal\", log_mean = -0.7, log_sd = 0.2}\n"),
      "study.toml");
  EXPECT_EQ(spec.eval.model.kind, ContactModelKind::sfc);
  EXPECT_DOUBLE_EQ(spec.eval.model.torsion_length, 4.0);
  EXPECT_EQ(spec.eval.space.kind, SpaceKind::projection);
  EXPECT_EQ(spec.fingers[0].mu.kind, MuDistribution::Kind::truncated_normal);
  EXPECT_EQ(spec.fingers[1].mu.kind, MuDistribution::Kind::lognormal);
  EXPECT_EQ(spec.fingers[2].mu.kind, MuDistribution::Kind::uniform);
  EXPECT_DOUBLE_EQ(spec.marker_sigma, 1.5);
  EXPECT_DOUBLE_EQ(spec.mass_rel_sd, 0.1);
  EXPECT_EQ(spec.grid_points(), 1u);
}

TEST(StudySpec, OutputFacetCountDefaultsOnAndCanBeTurnedOff) {
  EXPECT_TRUE(parse_study_spec(study_text(), "study.toml").eval.quality.count_facets);
  const StudySpec off =
      parse_study_spec(study_text("", "[output]\nfacet_count = false\n"), "study.toml");
  EXPECT_FALSE(off.eval.quality.count_facets);
}

TEST(StudySpec, MetricsNormDefaultsToL1AndCanBeLinf) {
  EXPECT_EQ(parse_study_spec(study_text(), "study.toml").eval.norm, GwsNorm::l1);
  EXPECT_EQ(parse_study_spec(study_text("", "[metrics]\nnorm = \"l1\"\n"), "study.toml").eval.norm,
            GwsNorm::l1);
  EXPECT_EQ(
      parse_study_spec(study_text("", "[metrics]\nnorm = \"linf\"\n"), "study.toml").eval.norm,
      GwsNorm::linf);
}

TEST(StudySpec, ExtraDisturbancesResolveSitesAndPositions) {
  const StudySpec spec = parse_study_spec(
      study_text(
          "",
          "[disturbances.extra.heavy]\n"
          "masses = [{site = \"bin3\", mass_g = 200}, {position = [0, 0, -60], mass_g = 50}]\n"),
      "study.toml");
  ASSERT_EQ(spec.disturbances.size(), 3u);
  EXPECT_EQ(spec.disturbances[2].name, "heavy");
  EXPECT_EQ(spec.disturbances[2].masses[0].site, "bin3");
  EXPECT_DOUBLE_EQ(spec.nominal_disturbances[2].force.z(), -0.25 * 9.81);
}

TEST(StudySpec, RandomBins) {
  const StudySpec spec = parse_study_spec(
      study_text("",
                 "[disturbances.random.R]\nsites = [\"bin0\", \"bin5\", \"bin7\"]\n"
                 "count = 2\nmass_g = 100\n"),
      "study.toml");
  ASSERT_EQ(spec.disturbances.size(), 3u);
  ASSERT_TRUE(spec.random_bins[2]);
  EXPECT_FALSE(spec.random_bins[0]);
  EXPECT_EQ(spec.random_bins[2]->sites[1].name, "bin5");
  EXPECT_EQ(spec.random_bins[2]->count, 2);
  EXPECT_EQ(spec.disturbances[2].masses.size(), 2u);
}

TEST(StudySpec, GridDecodesFirstAxisSlowest) {
  const StudySpec spec = parse_study_spec(
      study_text("", "[sweep]\nmu = [0.3, 0.5]\nmarker_sigma = [0, 1, 2]\n"), "study.toml");
  ASSERT_EQ(spec.grid_points(), 6u);
  const GridPoint p = grid_point(spec, 4);  // mu index 1, sigma index 1
  EXPECT_TRUE(p.mu_swept);
  EXPECT_DOUBLE_EQ(p.mu, 0.5);
  EXPECT_DOUBLE_EQ(p.marker_sigma, 1.0);
  EXPECT_EQ(p.axis_values, (std::vector<double>{0.5, 1.0}));
}

struct BadCase {
  const char* label;
  std::string text;
  const char* expected;  // a substring of the one-line message
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

class StudySpecErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(StudySpecErrors, NameTheKeyWithFileAndLine) {
  const std::string message = error_of(GetParam().text);
  EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
  EXPECT_EQ(message.rfind("study.toml:", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, StudySpecErrors,
    ::testing::Values(
        BadCase{"unknown_norm", study_text("", "[metrics]\nnorm = \"l2\"\n"),
                "field 'metrics.norm': unknown norm 'l2' (expected l1 or linf)"},
        BadCase{"norm_not_a_string", study_text("", "[metrics]\nnorm = 1\n"),
                "field 'metrics.norm'"},
        BadCase{"unknown_metrics_key", study_text("", "[metrics]\nnorms = \"l1\"\n"),
                "field 'metrics.norms': unknown key"},
        BadCase{"linf_facet_count",
                study_text("", "[metrics]\nnorm = \"linf\"\n[output]\nfacet_count = false\n"),
                "field 'output.facet_count': applies only to [metrics] norm = \"l1\""},
        BadCase{"unknown_top", study_text("colour = 1\n"),
                "study.toml:4: field 'colour': unknown key"},
        BadCase{"unknown_nested", study_text("", "[perturb]\nmarker_sigmaa = 1\n"),
                "field 'perturb.marker_sigmaa': unknown key"},
        BadCase{"unknown_in_marker",
                "seed = 1\nobject = \"" + kObject +
                    "\"\nsamples_per_point = 1\n[grasp]\n"
                    "markers = [{finger = \"a\", position = [1, 0, 0], colour = 2}]\n",
                "field 'grasp.markers[0].colour': unknown key"},
        BadCase{"seed_type", "seed = \"x\"\n" + study_text().substr(9),
                "field 'seed': must be an integer"},
        BadCase{"missing_grasp", "seed = 1\nobject = \"" + kObject + "\"\nsamples_per_point = 1\n",
                "field 'grasp': missing required key"},
        BadCase{"samples_zero", "seed = 1\nobject = \"" + kObject + "\"\nsamples_per_point = 0\n",
                "field 'samples_per_point': must be >= 1"},
        BadCase{"facet_count_type", study_text("", "[output]\nfacet_count = 1\n"),
                "field 'output.facet_count': must be"},
        BadCase{"output_unknown", study_text("", "[output]\nfacets = true\n"),
                "field 'output.facets': unknown key"},
        BadCase{"sigma_type", study_text("", "[perturb]\nmarker_sigma = \"big\"\n"),
                "field 'perturb.marker_sigma': must be a number"},
        BadCase{"sigma_negative", study_text("", "[perturb]\nmarker_sigma = -1\n"),
                "field 'perturb.marker_sigma': must be in [0, 1e+06], got -1"},
        BadCase{"uniform_bounds",
                study_text("", "[perturb]\nmu = {dist = \"uniform\", lo = 0.7, hi = 0.3}\n"),
                "field 'perturb.mu.hi': must be > lo"},
        BadCase{"normal_sd",
                study_text("",
                           "[perturb]\nmu = {dist = \"truncated_normal\", mean = 0.5, sd = 0, lo = "
                           "0, hi = 1}\n"),
                "field 'perturb.mu.sd': must be > 0"},
        BadCase{"normal_no_mass",
                study_text("",
                           "[perturb]\nmu = {dist = \"truncated_normal\", mean = 0.5, sd = 0.01, "
                           "lo = 0.9, hi = 1}\n"),
                "field 'perturb.mu': bounds [lo, hi] hold less than 0.1%"},
        BadCase{"lognormal_missing",
                study_text("", "[perturb]\nmu = {dist = \"lognormal\", log_mean = 0}\n"),
                "field 'perturb.mu.log_sd': missing required key"},
        BadCase{"dist_unknown", study_text("", "[perturb]\nmu = {dist = \"beta\"}\n"),
                "field 'perturb.mu.dist': unknown distribution 'beta'"},
        BadCase{"dist_extra_key",
                study_text("", "[perturb]\nmu = {dist = \"fixed\", value = 0.5, sd = 1}\n"),
                "field 'perturb.mu.sd': unknown key"},
        BadCase{"finger_unknown", study_text("", "[perturb.mu_per_finger]\npinky = 0.5\n"),
                "field 'perturb.mu_per_finger.pinky': no such finger"},
        BadCase{"disturbance_unknown",
                "seed = 1\nobject = \"" + kObject +
                    "\"\nsamples_per_point = 1\n"
                    "[grasp]\nmarkers = [{finger = \"a\", position = [1, 0, "
                    "0]}]\n[disturbances]\nnames = [\"D9\"]\n",
                "field 'disturbances.names[0]': no disturbance 'D9'"},
        BadCase{
            "site_unknown",
            study_text("", "[disturbances.extra.x]\nmasses = [{site = \"bin42\", mass_g = 1}]\n"),
            "field 'disturbances.extra.x.masses[0].site': unknown site 'bin42'"},
        BadCase{
            "bins_count",
            study_text("", "[disturbances.random.R]\nsites = [\"bin0\"]\ncount = 2\nmass_g = 1\n"),
            "field 'disturbances.random.R.count': must be at most the number of sites (1)"},
        BadCase{
            "bins_site",
            study_text(
                "",
                "[disturbances.random.R]\nsites = [\"bin0\", \"binX\"]\ncount = 1\nmass_g = 1\n"),
            "field 'disturbances.random.R.sites[1]': unknown site 'binX'"},
        BadCase{
            "bins_key",
            study_text("", "[disturbances.random.R]\nsites = [\"bin0\"]\ncount = 1\nmass = 1\n"),
            "field 'disturbances.random.R.mass': unknown key"},
        BadCase{"swept_twice", study_text("", "[perturb]\nmu = 0.5\n[sweep]\nmu = [0.3]\n"),
                "field 'sweep.mu': is both swept and set in [perturb]"},
        BadCase{"sweep_unknown", study_text("", "[sweep]\nedges = [4, 8]\n"),
                "field 'sweep.edges': unknown key"},
        // Integers are range-checked before narrowing (2^31 used to become negative, 2^32 + 3
        // to become 3, and a count of 2^32 + 1 to become 1).
        BadCase{"edges_overflow", study_text("[contact]\nmodel = \"pcwf\"\nedges = 2147483648\n"),
                "field 'contact.edges': must be in [3, 256], got 2147483648"},
        BadCase{"edges_wrap", study_text("[contact]\nmodel = \"pcwf\"\nedges = 4294967299\n"),
                "field 'contact.edges': must be in [3, 256], got 4294967299"},
        BadCase{
            "bins_count_wrap",
            study_text(
                "",
                "[disturbances.random.R]\nsites = [\"bin0\"]\ncount = 4294967297\nmass_g = 1\n"),
            "field 'disturbances.random.R.count': must be in [1, 2147483647], got 4294967297"},
        BadCase{"edges_wrong_model", study_text("[contact]\nmodel = \"sfc\"\nedges = 6\n"),
                "field 'contact.edges': applies only to model pcwf"},
        BadCase{"model_unknown", study_text("[contact]\nmodel = \"hard\"\n"),
                "field 'contact.model': unknown model 'hard'"},
        BadCase{"space_kind", study_text("[space]\nkind = \"4d\"\n"), "field 'space.kind'"},
        BadCase{
            "noise_with_contacts",
            "seed = 1\nobject = \"" + kObject +
                "\"\nsamples_per_point = 1\n"
                "[grasp]\ncontacts = [{finger = \"a\", point = [40, 0, 0], normal = [-1, 0, 0]}]\n"
                "[perturb]\nmarker_sigma = 1\n",
            "marker noise needs [grasp] markers"},
        BadCase{"duplicate_finger",
                "seed = 1\nobject = \"" + kObject +
                    "\"\nsamples_per_point = 1\n"
                    "[grasp]\nmarkers = [{finger = \"a\", position = [1, 0, 0]}, {finger = \"a\", "
                    "position = [0, 1, 0]}]\n",
                "field 'grasp.markers[1].finger': appears twice"},
        BadCase{"bad_toml", "seed = = 1\n", "study.toml:1: invalid TOML"}),
    [](const auto& info) { return std::string(info.param.label); });

TEST(StudySpec, MissingObjectFileIsNamed) {
  const std::string message =
      error_of("seed = 1\nobject = \"nowhere.toml\"\nsamples_per_point = 1\n");
  EXPECT_NE(message.find("study.toml:2: field 'object': no such file"), std::string::npos)
      << message;
}

// Found by fuzzing the trial-design reader, which shared the pattern: std::filesystem::exists
// threw filesystem_error for a name too long, and nothing caught it.
TEST(StudySpec, ObjectAndTrialsFilesThatCannotBeOpenedAreNamedAtTheirLine) {
  const std::string long_name(300, 'b');
  std::string message =
      error_of("seed = 1\nobject = \"" + long_name + "\"\nsamples_per_point = 1\n");
  EXPECT_NE(message.find("study.toml:2: field 'object': the file name is too long: "),
            std::string::npos)
      << message;
  message =
      error_of("seed = 1\nobject = \"" + kObject + "\"\n[grasp]\ntrials = \"" + long_name + "\"\n");
  EXPECT_NE(message.find("study.toml:4: field 'grasp.trials': the file name is too long: "),
            std::string::npos)
      << message;
  message = error_of("seed = 1\nobject = \"" + kObject + "\"\n[grasp]\ntrials = \"/\"\n");
  EXPECT_NE(message.find("study.toml:4: field 'grasp.trials': it is a directory, not a file: /"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace gwsweep
