// What a study's file records about its inputs and settings (jobs/study_provenance.hpp): the
// `gwsweep eval` options for each model and space, which disturbances are drawn per sample, and
// the recorded frame, wrenches and fingerprints, read back to the very doubles of the study.

#include "jobs/study_provenance.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <map>
#include <string>

#include "io/sha256.hpp"
#include "jobs/study_spec.hpp"
#include "tests/support/file_bytes.hpp"

namespace gwsweep {
namespace {

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kApparatus = kSource + "/examples/objects/reference_apparatus.toml";

StudySpec study(const std::string& sections) {
  const std::string text = "seed = 1\nsamples_per_point = 2\nobject = \"" + kApparatus +
                           "\"\n[grasp]\nmarkers = [{finger = \"a\", position = [40, 0, 0]}, "
                           "{finger = \"b\", position = [-40, 0, 0]}]\n" +
                           sections;
  return parse_study_spec(text, kSource + "/examples/studies/provenance_test.toml");
}

std::map<std::string, std::string> metadata(const StudySpec& spec) {
  std::map<std::string, std::string> out;
  for (const KeyValue& kv : provenance_key_value_metadata(spec)) out[kv.key] = kv.value;
  return out;
}

double parse(const std::string& text) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_EQ(r.ptr, text.data() + text.size()) << text;
  return v;
}

TEST(StudyProvenance, EvalArgumentsForEachModelAndSpace) {
  GraspEvalOptions o;
  o.frame.reference = Vec3(0.1, -2, 3.5);
  o.frame.torque_scale = 40;
  EXPECT_EQ(eval_arguments(o),
            "--model pcwf --edges 8 --ref 0.1,-2,3.5 --torque-scale 40 --space 6d");
  o.model.kind = ContactModelKind::sfc;
  o.model.torsion_length = 8.0 * 3.0 / 15.0;
  o.model.sampling = SfcSampling::graspit;
  o.space.kind = SpaceKind::slice;
  o.space.free = {kFx, kTy, kTz};
  o.space.fixed_values = {1, 0, -0.25};
  o.quality.count_facets = false;
  EXPECT_EQ(eval_arguments(o),
            "--model sfc --torsion-length 1.6 --sampling graspit --ref 0.1,-2,3.5 "
            "--torque-scale 40 --space slice --free fx,ty,tz --slice-at 1,0,-0.25 "
            "--no-facet-count");
  o.model.kind = ContactModelKind::frictionless;
  o.space.kind = SpaceKind::projection;
  o.quality.count_facets = true;
  EXPECT_EQ(eval_arguments(o),
            "--model frictionless --ref 0.1,-2,3.5 --torque-scale 40 --space projection "
            "--free fx,ty,tz");
}

TEST(StudyProvenance, WhichDisturbancesAreDrawnPerSample) {
  const std::string sets =
      "[disturbances]\nnames = [\"D1\"]\n[disturbances.random.R]\nsites = [\"bin0\", "
      "\"bin1\"]\ncount = 1\nmass_g = 50\n";
  const StudySpec plain = study(sets);
  EXPECT_FALSE(disturbance_is_drawn(plain, 0));
  EXPECT_TRUE(disturbance_is_drawn(plain, 1));
  EXPECT_TRUE(disturbance_is_drawn(study(sets + "[perturb]\nmass_rel_sd = 0.02\n"), 0));
  EXPECT_FALSE(disturbance_is_drawn(study(sets + "[sweep]\nmass_rel_sd = [0]\n"), 0));
  EXPECT_TRUE(disturbance_is_drawn(study(sets + "[sweep]\nmass_rel_sd = [0, 0.1]\n"), 0));
}

TEST(StudyProvenance, RecordedFrameWrenchesAndFingerprintsReadBackExactly) {
  const StudySpec spec = study("[disturbances]\nnames = [\"D1\", \"D4\"]\n");
  const auto m = metadata(spec);
  EXPECT_EQ(m.at("gwsweep.object_toml"), testing_support::file_bytes(kApparatus));
  EXPECT_EQ(m.at("gwsweep.object_sha256"), sha256_hex_of_file(kApparatus));
  EXPECT_EQ(m.at("gwsweep.study_sha256"), sha256_hex(spec.text));
  EXPECT_EQ(m.count("gwsweep.mesh_file"), 0u);  // a sphere has no mesh
  EXPECT_EQ(m.at("gwsweep.contact_model"), "pcwf");
  EXPECT_EQ(m.at("gwsweep.eval_arguments"), eval_arguments(spec.eval));
  EXPECT_EQ(parse(m.at("gwsweep.torque_scale_mm")), spec.eval.frame.torque_scale);
  const std::string ref = m.at("gwsweep.torque_reference_mm");
  const std::size_t c1 = ref.find(','), c2 = ref.find(',', c1 + 1);
  EXPECT_EQ(parse(ref.substr(0, c1)), spec.eval.frame.reference.x());
  EXPECT_EQ(parse(ref.substr(c1 + 1, c2 - c1 - 1)), spec.eval.frame.reference.y());
  EXPECT_EQ(parse(ref.substr(c2 + 1)), spec.eval.frame.reference.z());
  for (std::size_t k = 0; k < 2; ++k) {
    const Disturbance& d = spec.nominal_disturbances[k];
    const std::string text = m.at("gwsweep.disturbance." + d.name);
    EXPECT_EQ(text, wrench_text(d));
    std::size_t at = 0;
    for (int i = 0; i < 6; ++i) {
      const std::size_t end = text.find(',', at);
      const double v = parse(text.substr(at, end == std::string::npos ? end : end - at));
      EXPECT_EQ(v, i < 3 ? d.force[i] : d.torque[i - 3]) << d.name << " coordinate " << i;
      at = end + 1;
    }
  }
}

TEST(StudyProvenance, MeshObjectsRecordTheMeshFingerprint) {
  const std::string box = kSource + "/examples/objects/rounded_box.toml";
  const std::string text = "seed = 1\nsamples_per_point = 2\nobject = \"" + box +
                           "\"\n[grasp]\nmarkers = [{finger = \"a\", position = [40, 0, 0]}, "
                           "{finger = \"b\", position = [-40, 0, 0]}]\n";
  const StudySpec spec = parse_study_spec(text, kSource + "/examples/studies/provenance_test.toml");
  ASSERT_FALSE(spec.object.mesh_path.empty());
  const auto m = metadata(spec);
  EXPECT_EQ(m.at("gwsweep.mesh_sha256"), sha256_hex_of_file(spec.object.mesh_path));
  EXPECT_TRUE(std::filesystem::path(m.at("gwsweep.mesh_file")).is_absolute());
}

}  // namespace
}  // namespace gwsweep
