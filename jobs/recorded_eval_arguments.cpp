#include "jobs/recorded_eval_arguments.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <set>
#include <vector>

#include "kernels/contact_models.hpp"

namespace gwsweep {
namespace {

constexpr std::array<std::string_view, 6> kCoordinateNames = {"fx", "fy", "fz", "tx", "ty", "tz"};

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("gwsweep.eval_arguments: " + what);
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    parts.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

double finite_number(std::string_view text, std::string_view option) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    refuse(std::string(option) + " expects a finite number, got '" + std::string(text) + "'");
  return value;
}

std::array<double, 3> number_triple(std::string_view text, std::string_view option) {
  const std::vector<std::string_view> parts = split(text, ',');
  if (parts.size() != 3)
    refuse(std::string(option) + " expects three numbers, got '" + std::string(text) + "'");
  return {finite_number(parts[0], option), finite_number(parts[1], option),
          finite_number(parts[2], option)};
}

std::array<int, 3> coordinate_triple(std::string_view text) {
  const std::vector<std::string_view> parts = split(text, ',');
  if (parts.size() != 3)
    refuse("--free expects three coordinates, got '" + std::string(text) + "'");
  std::array<int, 3> out{};
  for (std::size_t j = 0; j < 3; ++j) {
    const auto it = std::find(kCoordinateNames.begin(), kCoordinateNames.end(), parts[j]);
    if (it == kCoordinateNames.end())
      refuse("--free: unknown coordinate '" + std::string(parts[j]) + "'");
    out[j] = static_cast<int>(it - kCoordinateNames.begin());
    if (std::find(out.begin(), out.begin() + static_cast<long>(j), out[j]) !=
        out.begin() + static_cast<long>(j))
      refuse("--free names '" + std::string(parts[j]) + "' twice");
  }
  return out;
}

}  // namespace

GraspEvalOptions parse_recorded_eval_arguments(std::string_view text) {
  GraspEvalOptions options;
  std::vector<std::string_view> tokens;
  for (std::string_view token : split(text, ' '))
    if (!token.empty()) tokens.push_back(token);
  std::set<std::string_view> seen;
  bool has_model = false, has_space = false, has_scale = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string_view option = tokens[i];
    if (!seen.insert(option).second) refuse("'" + std::string(option) + "' appears twice");
    if (option == "--no-facet-count") {
      options.quality.count_facets = false;
      continue;
    }
    if (i + 1 >= tokens.size()) refuse("'" + std::string(option) + "' has no value");
    const std::string_view value = tokens[++i];
    ContactModel& model = options.model;
    if (option == "--model") {
      has_model = true;
      if (const std::optional<ContactModelKind> named = contact_model_kind_named(value)) {
        model.kind = *named;
      } else {
        refuse("unknown --model '" + std::string(value) + "'");
      }
    } else if (option == "--edges") {
      int edges = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), edges);
      if (error != std::errc() || end != value.data() + value.size() || edges < 3 ||
          edges > kMaxFrictionEdges)
        refuse("--edges expects an integer in [3, " + std::to_string(kMaxFrictionEdges) +
               "], got '" + std::string(value) + "'");
      model.edges = edges;
    } else if (option == "--torsion-length") {
      model.torsion_length = finite_number(value, option);
      if (model.torsion_length < 0.0) refuse("--torsion-length is negative");
    } else if (option == "--sampling") {
      const std::optional<SfcSampling> named = sfc_sampling_named(value);
      if (!named) refuse("unknown --sampling '" + std::string(value) + "'");
      model.sampling = *named;
    } else if (option == "--ref") {
      const std::array<double, 3> c = number_triple(value, option);
      options.frame.reference = Vec3(c[0], c[1], c[2]);
    } else if (option == "--torque-scale") {
      has_scale = true;
      options.frame.torque_scale = finite_number(value, option);
      if (!(options.frame.torque_scale > 0.0)) refuse("--torque-scale is not positive");
    } else if (option == "--space") {
      has_space = true;
      if (value == "6d") {
        options.space.kind = SpaceKind::full6d;
      } else if (value == "slice") {
        options.space.kind = SpaceKind::slice;
      } else if (value == "projection") {
        options.space.kind = SpaceKind::projection;
      } else {
        refuse("unknown --space '" + std::string(value) + "'");
      }
    } else if (option == "--free") {
      options.space.free = coordinate_triple(value);
    } else if (option == "--slice-at") {
      options.space.fixed_values = number_triple(value, option);
    } else if (option == "--norm") {
      if (value == "l1") {
        options.norm = GwsNorm::l1;
      } else if (value == "linf") {
        options.norm = GwsNorm::linf;
      } else {
        refuse("unknown --norm '" + std::string(value) + "'");
      }
    } else {
      refuse("unknown option '" + std::string(option) + "'");
    }
  }
  // eval_arguments always writes these three; without them the settings are a guess.
  if (!has_model) refuse("no --model");
  if (!has_space) refuse("no --space");
  if (!has_scale) refuse("no --torque-scale");
  return options;
}

}  // namespace gwsweep
