#include "jobs/trial_synthesis.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/eval_table.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/object_loader.hpp"
#include "engine/formats/toml_fields.hpp"
#include "engine/formats/trials_csv.hpp"
#include "jobs/model_toml.hpp"
#include "jobs/sampler.hpp"

namespace gwsweep {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr std::size_t kMaxSubjectNameLength = 64;
// A disturbance name is written as a CSV field: at most this long (the trials reader's limit).
constexpr std::size_t kMaxFieldLength = kMaxTrialFieldBytes;

// ---------------------------------------------------------------------------------------------
// Reading the design file.

std::int64_t as_integer_in(const TomlFields& f, const toml::node& node, std::string_view path,
                           std::int64_t minimum, std::int64_t maximum) {
  const auto* i = node.as_integer();
  if (!i) f.fail(node, path, "must be an integer");
  if (i->get() < minimum || i->get() > maximum) {
    f.fail(node, path,
           "must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " +
               std::to_string(i->get()));
  }
  return i->get();
}

std::string format_short(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// A required key of the top-level table: a missing one is reported at line 1 (the root table
// itself has no line).
const toml::node& required_top(const TomlFields& f, const toml::table& root, std::string_view key) {
  if (const toml::node* node = root.get(key)) return *node;
  f.fail_at_line(1, key, "missing required key");
}

// [contact] as in a study (jobs/model_toml.hpp), plus the design's `mu`.
ContactModel read_contact(const TomlFields& f, const toml::table& root, double& mu) {
  const ContactModel model = read_contact_section(f, root, {"mu"});
  if (const toml::node* node = root.get("contact")) {
    if (const toml::node* m = node->as_table()->get("mu")) mu = f.as_non_negative(*m, "contact.mu");
  }
  return model;
}

bool is_name_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

void read_subjects(const TomlFields& f, const toml::table& root, TrialDesign& design) {
  const toml::node& node = required_top(f, root, "subjects");
  const toml::array& list = f.as_array(node, "subjects");
  if (list.empty()) f.fail(node, "subjects", "must list at least one subject");
  const double radius = design.sphere().radius;
  const double max_spread = kMaxSpreadPerRadius * radius;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "subjects[" + std::to_string(i) + "]";
    const toml::table& e = f.as_table(list[i], path);
    f.reject_unknown_keys(e, path, {"name", "spread_mm", "thumb_azimuth_deg", "latitude_deg"});
    TrialSubject subject;
    const std::string name_path = join_key(path, "name");
    const toml::node& name_node = f.required(e, path, "name");
    subject.name = f.as_string(name_node, name_path);
    if (subject.name.empty() || subject.name.size() > kMaxSubjectNameLength ||
        !std::all_of(subject.name.begin(), subject.name.end(), is_name_character)) {
      f.fail(name_node, name_path,
             "must be 1 to 64 characters among A-Z a-z 0-9 _ -, got " +
                 quoted_for_message(subject.name));
    }
    for (const TrialSubject& other : design.subjects) {
      if (other.name == subject.name) {
        f.fail(name_node, name_path,
               "subject " + quoted_for_message(subject.name) + " appears twice");
      }
    }
    const std::string spread_path = join_key(path, "spread_mm");
    const toml::node& spread_node = f.required(e, path, "spread_mm");
    subject.spread_mm = f.as_non_negative(spread_node, spread_path);
    if (subject.spread_mm > max_spread) {
      f.fail(spread_node, spread_path,
             "must be at most half the sphere's radius (" + format_short(max_spread) +
                 " mm), got " + format_short(subject.spread_mm));
    }
    if (const toml::node* n = e.get("thumb_azimuth_deg")) {
      subject.thumb_azimuth_deg = f.as_finite(*n, join_key(path, "thumb_azimuth_deg"));
    }
    if (const toml::node* n = e.get("latitude_deg")) {
      const std::string lat_path = join_key(path, "latitude_deg");
      subject.latitude_deg = f.as_finite(*n, lat_path);
      if (!(subject.latitude_deg > -90.0 && subject.latitude_deg < 90.0)) {
        f.fail(*n, lat_path, "must be in (-90, 90), got " + format_short(subject.latitude_deg));
      }
    }
    design.subjects.push_back(std::move(subject));
  }
}

// A disturbance name goes into the CSV as a field: no comma, no control character, no blank at
// either end, not empty, not too long.
bool writable_field(std::string_view text) {
  if (text.empty() || text.size() > kMaxFieldLength) return false;
  if (text.front() == ' ' || text.front() == '\t' || text.back() == ' ' || text.back() == '\t')
    return false;
  for (char c : text) {
    if (c == ',' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  }
  return true;
}

void read_trials(const TomlFields& f, const toml::table& root, TrialDesign& design) {
  const toml::node& node = required_top(f, root, "trials");
  const toml::table& t = f.as_table(node, "trials");
  f.reject_unknown_keys(
      t, "trials",
      {"blocked_blocks", "block_length", "random_trials", "disturbances", "order", "adaptation"});
  if (const toml::node* n = t.get("blocked_blocks")) {
    design.blocked_blocks =
        static_cast<int>(as_integer_in(f, *n, "trials.blocked_blocks", 0, kMaxTrialsPerSubject));
  }
  if (const toml::node* n = t.get("block_length")) {
    design.block_length =
        static_cast<int>(as_integer_in(f, *n, "trials.block_length", 1, kMaxTrialsPerSubject));
  }
  if (const toml::node* n = t.get("random_trials")) {
    design.random_trials =
        static_cast<int>(as_integer_in(f, *n, "trials.random_trials", 0, kMaxTrialsPerSubject));
  }
  // Disturbances: the listed sets of the object, or all of them in file order.
  std::vector<const DisturbanceSpec*> chosen;
  if (const toml::node* n = t.get("disturbances")) {
    const toml::array& names = f.as_array(*n, "trials.disturbances");
    if (names.empty()) f.fail(*n, "trials.disturbances", "must list at least one disturbance");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string path = "trials.disturbances[" + std::to_string(i) + "]";
      const DisturbanceSpec* found = &object_disturbance(f, names[i], path, design.object);
      if (std::find(chosen.begin(), chosen.end(), found) != chosen.end()) {
        f.fail(names[i], path, "disturbance " + quoted_for_message(found->name) + " appears twice");
      }
      chosen.push_back(found);
    }
  } else {
    for (const DisturbanceSpec& d : design.object.disturbances) chosen.push_back(&d);
    if (chosen.empty()) {
      f.fail(t, "trials.disturbances",
             "the object " + design.object.source.string() + " has no disturbance sets");
    }
  }
  for (const DisturbanceSpec* d : chosen) {
    if (!writable_field(d->name)) {
      f.fail(
          t.get("disturbances") ? *t.get("disturbances") : static_cast<const toml::node&>(t),
          "trials.disturbances",
          "disturbance name " + quoted_for_message(d->name) +
              " cannot be a CSV field (empty, a comma, a control character or blanks at an end)");
    }
    design.disturbances.push_back(disturbance_from_spec(*d, design.object));
  }
  const auto n_d = static_cast<int>(design.disturbances.size());
  if (design.blocked_blocks % n_d != 0) {
    f.fail(t.get("blocked_blocks") ? *t.get("blocked_blocks") : static_cast<const toml::node&>(t),
           "trials.blocked_blocks",
           "must be a multiple of the number of disturbances (" + std::to_string(n_d) + "), got " +
               std::to_string(design.blocked_blocks));
  }
  if (design.random_trials % n_d != 0) {
    f.fail(t.get("random_trials") ? *t.get("random_trials") : static_cast<const toml::node&>(t),
           "trials.random_trials",
           "must be a multiple of the number of disturbances (" + std::to_string(n_d) + "), got " +
               std::to_string(design.random_trials));
  }
  const int total = design.trials_per_subject();
  if (total < 1 || total > kMaxTrialsPerSubject) {
    f.fail(t, "trials",
           "blocked_blocks * block_length + random_trials must be in [1, " +
               std::to_string(kMaxTrialsPerSubject) + "], got " + std::to_string(total));
  }
  if (const toml::node* n = t.get("order")) {
    const std::string order = f.as_string(*n, "trials.order");
    if (order == "blocked_first") {
      design.order = TrialOrder::blocked_first;
    } else if (order == "random_first") {
      design.order = TrialOrder::random_first;
    } else if (order == "alternate") {
      design.order = TrialOrder::alternate;
    } else {
      f.fail(*n, "trials.order",
             "must be \"blocked_first\", \"random_first\" or \"alternate\", got " +
                 quoted_for_message(order));
    }
  }
  const toml::node& a = f.required(t, "trials", "adaptation");
  design.adaptation = f.as_finite(a, "trials.adaptation");
  if (!(design.adaptation >= 0.0 && design.adaptation <= 1.0)) {
    f.fail(a, "trials.adaptation", "must be in [0, 1], got " + format_short(design.adaptation));
  }
}

// ---------------------------------------------------------------------------------------------
// Geometry.

Vec3 direction(double azimuth_rad, double latitude_rad) {
  return Vec3(std::cos(latitude_rad) * std::cos(azimuth_rad),
              std::cos(latitude_rad) * std::sin(azimuth_rad), std::sin(latitude_rad));
}

// Nominal azimuths (degrees) of thumb, index and middle.
std::array<double, 3> finger_azimuths_deg(const TrialDesign& design, const TrialSubject& subject) {
  const double thumb = subject.thumb_azimuth_deg;
  return {thumb, thumb + 180.0 - design.finger_spacing_deg / 2.0,
          thumb + 180.0 + design.finger_spacing_deg / 2.0};
}

// The fingers' common prefix of their stream names.
constexpr const char* kJitterStream = "jitter";

// Fisher-Yates on `items` driven by `stream` (from the last element down).
template <typename T>
void shuffle(std::vector<T>& items, SampleStream& stream) {
  for (std::size_t i = items.size(); i-- > 1;) {
    auto j = static_cast<std::size_t>(stream.uniform() * static_cast<double>(i + 1));
    j = std::min(j, i);
    std::swap(items[i], items[j]);
  }
}

// 1 - c(a) for c(a) = E[cos theta] = integral_0^inf e^-y (1 + a y)^(-1/2) dy, computed as
// integral_0^inf e^-y (1 - (1 + a y)^(-1/2)) dy (the integral of e^-y being 1) with the integrand
// written without cancellation, a y / (s (s + 1)), s = sqrt(1 + a y), so that small spreads keep
// their relative precision. Composite Simpson's rule on [0, 64] (the tail beyond 64 is below
// e^-64 relative).
double one_minus_mean_cosine(double a) {
  constexpr int kIntervals = 8192;  // even
  constexpr double kUpper = 64.0;
  const double h = kUpper / kIntervals;
  double sum = 0.0;
  for (int i = 1; i <= kIntervals; ++i) {  // the integrand is 0 at y = 0
    const double y = h * i;
    const double s = std::sqrt(1.0 + a * y);
    const double v = std::exp(-y) * (a * y) / (s * (s + 1.0));
    const double weight = i == kIntervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += weight * v;
  }
  return sum * h / 3.0;
}

std::string sanitized(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return out;
}

std::string trial_number_text(int number, int width) {
  std::string digits = std::to_string(number);
  if (static_cast<int>(digits.size()) < width)
    digits.insert(0, static_cast<std::size_t>(width) - digits.size(), '0');
  return digits;
}

}  // namespace

const char* trial_condition_name(TrialCondition condition) {
  return condition == TrialCondition::blocked ? "blocked" : "random";
}

TrialDesign parse_trial_design(const std::string& text, const std::filesystem::path& source) {
  const TomlFields f(source);
  const toml::table root = parse_toml_text(text, source);
  f.reject_unknown_keys(root, "",
                        {"seed", "object", "marker_offset", "finger_spacing_deg", "subjects",
                         "trials", "contact", "space"});
  const toml::node& seed_node = required_top(f, root, "seed");
  const auto seed = static_cast<std::uint64_t>(
      as_integer_in(f, seed_node, "seed", 0, std::numeric_limits<std::int64_t>::max()));
  const toml::node& object_node = required_top(f, root, "object");
  const std::filesystem::path object_path = f.as_readable_file(object_node, "object");
  TrialDesign design(load_object_spec(object_path));
  if (design.object.surface.sphere() == nullptr) {
    f.fail(object_node, "object",
           "the surface of " + object_path.string() +
               " must be a sphere (tripods are placed by azimuth and latitude on it)");
  }
  design.source = source;
  design.seed = seed;
  if (const toml::node* n = root.get("marker_offset")) {
    design.marker_offset = f.as_non_negative(*n, "marker_offset");
  }
  if (const toml::node* n = root.get("finger_spacing_deg")) {
    design.finger_spacing_deg = f.as_finite(*n, "finger_spacing_deg");
    if (!(design.finger_spacing_deg > 0.0 && design.finger_spacing_deg < 360.0)) {
      f.fail(*n, "finger_spacing_deg",
             "must be in (0, 360), got " + format_short(design.finger_spacing_deg));
    }
  }
  read_subjects(f, root, design);
  read_trials(f, root, design);
  design.eval.model = read_contact(f, root, design.mu);
  design.eval.frame = design.object.torque_frame;
  design.eval.space = read_space_section(f, root);
  // Every trial must read back: the trials reader takes at most kMaxTrialRows rows.
  const auto rows = static_cast<long long>(design.subjects.size()) * design.trials_per_subject() *
                    static_cast<long long>(kTripodFingers.size());
  if (rows > kMaxTrialRows) {
    f.fail(required_top(f, root, "subjects"), "subjects",
           "the design has " + std::to_string(rows) + " CSV rows, more than the trials reader's " +
               std::to_string(kMaxTrialRows));
  }
  return design;
}

TrialDesign load_trial_design(const std::filesystem::path& path) {
  // A directory, FIFO, symlink loop or UTF-16 file is refused here with a clear message.
  return parse_trial_design(read_input_text(path, "design file"), path);
}

std::array<Contact, 3> tripod_contacts(const TrialDesign& design, const TrialSubject& subject,
                                       double rotation_deg) {
  const SphereSurface& sphere = design.sphere();
  const std::array<double, 3> azimuths = finger_azimuths_deg(design, subject);
  std::array<Contact, 3> contacts;
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec3 u =
        direction((azimuths[k] + rotation_deg) * kDegree, subject.latitude_deg * kDegree);
    contacts[k].point = sphere.center + sphere.radius * u;
    contacts[k].normal = -u;
    contacts[k].mu = design.mu;
  }
  return contacts;
}

std::vector<AdaptedRotation> adapted_rotations(const TrialDesign& design) {
  const std::size_t n_d = design.disturbances.size();
  constexpr int kSteps = static_cast<int>(360.0 / kRotationStepDeg);
  GraspEvaluator evaluator(design.eval, design.disturbances);
  std::vector<AdaptedRotation> out;
  out.reserve(design.subjects.size() * n_d);
  std::vector<double> q_w(n_d);
  // q[step][d]: Q_w of disturbance d at delta = -180 + step * kRotationStepDeg.
  std::vector<std::vector<double>> q(kSteps, std::vector<double>(n_d));
  for (std::size_t s = 0; s < design.subjects.size(); ++s) {
    for (int step = 0; step < kSteps; ++step) {
      const double delta = -180.0 + step * kRotationStepDeg;
      const std::array<Contact, 3> contacts = tripod_contacts(design, design.subjects[s], delta);
      evaluator.evaluate(contacts, q_w);
      q[static_cast<std::size_t>(step)] = q_w;
    }
    const auto zero_step = static_cast<std::size_t>(180.0 / kRotationStepDeg);
    for (std::size_t d = 0; d < n_d; ++d) {
      double q_min = std::numeric_limits<double>::infinity();
      for (int step = 0; step < kSteps; ++step)
        q_min = std::min(q_min, q[static_cast<std::size_t>(step)][d]);
      AdaptedRotation r;
      r.subject = s;
      r.disturbance = d;
      r.q_w_nominal = q[zero_step][d];
      r.delta_deg = 0.0;
      r.q_w_adapted = r.q_w_nominal;
      if (std::isfinite(q_min)) {
        const double threshold = q_min + kRotationTieRelTol * std::abs(q_min);
        bool found = false;
        for (int step = 0; step < kSteps; ++step) {
          const double value = q[static_cast<std::size_t>(step)][d];
          if (!(value <= threshold)) continue;
          const double delta = -180.0 + step * kRotationStepDeg;
          // Smallest |delta| wins; at equal |delta| the positive one.
          if (!found || std::abs(delta) < std::abs(r.delta_deg) ||
              (std::abs(delta) == std::abs(r.delta_deg) && delta > r.delta_deg)) {
            r.delta_deg = delta;
            r.q_w_adapted = value;
            found = true;
          }
        }
      }
      out.push_back(r);
    }
  }
  return out;
}

std::vector<SynthesizedTrial> synthesize_trials(const TrialDesign& design) {
  const std::vector<AdaptedRotation> rotations = adapted_rotations(design);
  return synthesize_trials(design, rotations);
}

std::vector<SynthesizedTrial> synthesize_trials(const TrialDesign& design,
                                                std::span<const AdaptedRotation> rotations) {
  const std::size_t n_d = design.disturbances.size();
  if (rotations.size() != design.subjects.size() * n_d) {
    throw std::invalid_argument("synthesize_trials: need one rotation per subject and disturbance");
  }
  const SphereSurface& sphere = design.sphere();
  const double r = sphere.radius;
  const int total = design.trials_per_subject();
  const int width = std::max(2, static_cast<int>(std::to_string(total).size()));
  std::vector<SynthesizedTrial> trials;
  trials.reserve(design.subjects.size() * static_cast<std::size_t>(total));

  for (std::size_t s = 0; s < design.subjects.size(); ++s) {
    const TrialSubject& subject = design.subjects[s];
    const std::uint64_t subject_base = static_cast<std::uint64_t>(s) * 1000u;
    const double sigma = tangent_jitter_sd(subject.spread_mm, r);
    const std::array<double, 3> azimuths = finger_azimuths_deg(design, subject);

    // The subject's block order and random order.
    std::vector<std::size_t> block_disturbances;
    for (int b = 0; b < design.blocked_blocks; ++b)
      block_disturbances.push_back(static_cast<std::size_t>(b) % n_d);
    SampleStream blocked_stream(design.seed, subject_base, "order/blocked");
    shuffle(block_disturbances, blocked_stream);
    std::vector<std::size_t> random_disturbances;
    for (int t = 0; t < design.random_trials; ++t)
      random_disturbances.push_back(static_cast<std::size_t>(t) % n_d);
    SampleStream random_stream(design.seed, subject_base, "order/random");
    shuffle(random_disturbances, random_stream);

    // The trials without positions: condition, block, position, disturbance, rotation.
    std::vector<SynthesizedTrial> blocked;
    for (int b = 0; b < design.blocked_blocks; ++b) {
      const std::size_t d = block_disturbances[static_cast<std::size_t>(b)];
      for (int p = 1; p <= design.block_length; ++p) {
        SynthesizedTrial t;
        t.subject = s;
        t.condition = TrialCondition::blocked;
        t.block = b + 1;
        t.position_in_block = p;
        t.disturbance = d;
        t.rotation_deg = p == 1 ? 0.0 : design.adaptation * rotations[s * n_d + d].delta_deg;
        blocked.push_back(std::move(t));
      }
    }
    std::vector<SynthesizedTrial> random;
    for (int p = 1; p <= design.random_trials; ++p) {
      SynthesizedTrial t;
      t.subject = s;
      t.condition = TrialCondition::random;
      t.block = 0;
      t.position_in_block = p;
      t.disturbance = random_disturbances[static_cast<std::size_t>(p - 1)];
      t.rotation_deg = 0.0;
      random.push_back(std::move(t));
    }
    const bool blocked_first = design.order == TrialOrder::blocked_first ||
                               (design.order == TrialOrder::alternate && s % 2 == 0);
    std::vector<SynthesizedTrial>& first = blocked_first ? blocked : random;
    std::vector<SynthesizedTrial>& second = blocked_first ? random : blocked;

    int number = 0;
    for (std::vector<SynthesizedTrial>* part : {&first, &second}) {
      for (SynthesizedTrial& t : *part) {
        t.number = ++number;
        t.id = subject.name + "_t" + trial_number_text(t.number, width);
        const double lat = subject.latitude_deg * kDegree;
        for (std::size_t k = 0; k < 3; ++k) {
          const double az = (azimuths[k] + t.rotation_deg) * kDegree;
          const Vec3 u = direction(az, lat);
          const Vec3 east(-std::sin(az), std::cos(az), 0.0);
          const Vec3 north(-std::sin(lat) * std::cos(az), -std::sin(lat) * std::sin(az),
                           std::cos(lat));
          SampleStream jitter(design.seed, subject_base + static_cast<std::uint64_t>(t.number),
                              stream_name_hash(kJitterStream, kTripodFingers[k]));
          const double z1 = jitter.normal();
          const double z2 = jitter.normal();
          const Vec3 q = r * u + sigma * (z1 * east + z2 * north);
          const Vec3 outward = q / q.norm();
          t.fingers[k].contact = sphere.center + r * outward;
          t.fingers[k].marker = t.fingers[k].contact + design.marker_offset * outward;
        }
        trials.push_back(std::move(t));
      }
    }
  }
  return trials;
}

std::string format_trials_csv(const TrialDesign& design, std::span<const SynthesizedTrial> trials,
                              std::span<const AdaptedRotation> rotations,
                              std::string_view design_label) {
  std::string out;
  out += "# SYNTHETIC trials generated by gwsweep synthesize-trials from " +
         sanitized(design_label) + " (seed " + std::to_string(design.seed) +
         "): not recorded data\n";
  const char* order = design.order == TrialOrder::blocked_first  ? "blocked_first"
                      : design.order == TrialOrder::random_first ? "random_first"
                                                                 : "alternate";
  out += "# model: docs/synthetic-trials.md; adaptation " + format_short(design.adaptation) +
         ", order " + order + ", " + std::to_string(design.blocked_blocks) + " blocks of " +
         std::to_string(design.block_length) + " + " + std::to_string(design.random_trials) +
         " random trials per subject, marker offset " + format_short(design.marker_offset) +
         " mm, finger spacing " + format_short(design.finger_spacing_deg) + " deg, mu " +
         format_short(design.mu) + "\n";
  out +=
      "# delta_D: rotation (deg) of the tripod minimising Q_w of D; [Q_w nominal -> adapted, N]\n";
  for (std::size_t s = 0; s < design.subjects.size(); ++s) {
    const TrialSubject& subject = design.subjects[s];
    out += "# " + subject.name + ": spread " + format_short(subject.spread_mm) +
           " mm, thumb azimuth " + format_short(subject.thumb_azimuth_deg) + " deg, latitude " +
           format_short(subject.latitude_deg) + " deg;";
    for (const AdaptedRotation& r : rotations) {
      if (r.subject != s) continue;
      out += " " + design.disturbances[r.disturbance].name + " " + format_short(r.delta_deg) +
             " [" + format_short(r.q_w_nominal) + " -> " + format_short(r.q_w_adapted) + "]";
    }
    out += "\n";
  }
  out += "trial,finger,mx,my,mz,subject,condition,block,position_in_block,disturbance\n";
  for (const SynthesizedTrial& t : trials) {
    const std::string factors = design.subjects[t.subject].name + "," +
                                trial_condition_name(t.condition) + "," + std::to_string(t.block) +
                                "," + std::to_string(t.position_in_block) + "," +
                                design.disturbances[t.disturbance].name;
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3& m = t.fingers[k].marker;
      out += t.id + "," + kTripodFingers[k] + "," + format_metric(m[0]) + "," +
             format_metric(m[1]) + "," + format_metric(m[2]) + "," + factors + "\n";
    }
  }
  return out;
}

double expected_rms_spread(double tangent_sd, double radius) {
  const double a = 2.0 * tangent_sd * tangent_sd / (radius * radius);
  const double one_minus_c = one_minus_mean_cosine(a);
  // 1 - c^2 = (1 - c)(1 + c).
  return radius * std::sqrt(std::max(0.0, one_minus_c * (2.0 - one_minus_c)));
}

double tangent_jitter_sd(double spread_mm, double radius) {
  if (!(spread_mm > 0.0)) return 0.0;
  if (!(spread_mm < radius)) {
    throw std::invalid_argument("tangent_jitter_sd: the spread must be below the sphere's radius");
  }
  double lo = 0.0;
  double hi = spread_mm;
  while (expected_rms_spread(hi, radius) < spread_mm) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (expected_rms_spread(mid, radius) < spread_mm)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace gwsweep
