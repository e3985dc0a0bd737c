#include "cli/option_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_limits.hpp"
#include "engine/formats/text_fields.hpp"
#include "kernels/wrench.hpp"

namespace gwsweep::cli {
namespace {

// Coordinate names in wrench order (docs/semantics.md section 1): the index is the WrenchCoord.
constexpr std::array<std::string_view, kWrenchDim> kCoordinateNames = {"fx", "fy", "fz",
                                                                       "tx", "ty", "tz"};
constexpr std::size_t kTripleSize = 3;
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

std::string shortest(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// Each *_problem function returns what is wrong with `text` ("" when nothing) and stores the
// parsed value through `out`: the validators and the conversions share them, so they cannot
// disagree.
std::string number_problem(std::string_view text, double* out) {
  const ParsedNumber parsed = parse_number(text);
  if (parsed.status == NumberStatus::out_of_range)
    return quoted_for_message(text) + " is out of the range of a double";
  if (parsed.status != NumberStatus::ok) return quoted_for_message(text) + " is not a number";
  if (!std::isfinite(parsed.value)) return quoted_for_message(text) + " is not finite";
  *out = parsed.value;
  return {};
}

std::string integer_problem(std::string_view text, int* out) {
  const ParsedInt parsed = parse_int(text);
  if (parsed.status != NumberStatus::ok) return quoted_for_message(text) + " is not an integer";
  *out = parsed.value;
  return {};
}

// A number's problem with the range [lo, hi] (input_limits.hpp) added.
std::string bounded_number_problem(std::string_view text, double lo, double hi, double* out) {
  double value = 0.0;
  std::string problem = number_problem(text, &value);
  if (!problem.empty()) return problem;
  problem = input_limits::range_problem(value, lo, hi);
  if (!problem.empty()) return quoted_for_message(text) + " " + problem;
  *out = value;
  return {};
}

std::string list_problem(std::string_view text, std::size_t count, const std::string& shape,
                         std::vector<double>* out, double max_abs = kUnbounded) {
  const std::vector<std::string_view> parts = split_commas(text);
  if (parts.size() != count)
    return "expected " + std::to_string(count) + " comma-separated numbers " + shape + ", got " +
           std::to_string(parts.size()) + " in " + quoted_for_message(text);
  out->assign(count, 0.0);
  for (std::size_t i = 0; i < count; ++i) {
    const std::string problem = bounded_number_problem(parts[i], -max_abs, max_abs, &(*out)[i]);
    if (!problem.empty())
      return "number " + std::to_string(i + 1) + " of " + shape + ": " + problem;
  }
  return {};
}

std::string triple_problem(std::string_view text, std::array<int, 3>* out) {
  const std::vector<std::string_view> parts = split_commas(text);
  if (parts.size() != kTripleSize)
    return "expected 3 comma-separated coordinate names among fx,fy,fz,tx,ty,tz, got " +
           std::to_string(parts.size()) + " in " + quoted_for_message(text);
  for (std::size_t i = 0; i < kTripleSize; ++i) {
    const auto found = std::find(kCoordinateNames.begin(), kCoordinateNames.end(), parts[i]);
    if (found == kCoordinateNames.end())
      return quoted_for_message(parts[i]) + " is not a coordinate name (fx fy fz tx ty tz)";
    (*out)[i] = static_cast<int>(found - kCoordinateNames.begin());
  }
  std::sort(out->begin(), out->end());
  if (std::adjacent_find(out->begin(), out->end()) != out->end())
    return "the three coordinates must differ, got " + quoted_for_message(text);
  return {};
}

}  // namespace

CLI::Validator finite_number(double minimum, bool strictly_above) {
  const std::string bound = (strictly_above ? "> " : ">= ") + shortest(minimum);
  return CLI::Validator(
      [minimum, strictly_above, bound](std::string& text) -> std::string {
        double value = 0.0;
        std::string problem = number_problem(text, &value);
        if (!problem.empty()) return problem;
        if (strictly_above ? !(value > minimum) : !(value >= minimum))
          return quoted_for_message(text) + " must be " + bound;
        return {};
      },
      "");
}

CLI::Validator number_in_range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double value = 0.0;
        return bounded_number_problem(text, lo, hi, &value);
      },
      "");
}

CLI::Validator mu_value() { return number_in_range(0.0, input_limits::kMaxMu); }

CLI::Validator torsion_length_value() {
  return number_in_range(0.0, input_limits::kMaxTorsionLengthMm);
}

CLI::Validator torque_scale_value() {
  return number_in_range(input_limits::kMinLengthMm, input_limits::kMaxLengthMm);
}

CLI::Validator reference_point_value() {
  return number_list(3, "X,Y,Z", input_limits::kMaxCoordinateMm);
}

CLI::Validator slice_values_value() {
  return number_list(3, "V1,V2,V3", input_limits::kMaxWrenchComponent);
}

CLI::Validator disturbance_value() {
  return name_or_number_list(6, "FX,FY,FZ,TX,TY,TZ", input_limits::kMaxWrenchComponent);
}

CLI::Validator integer_at_least(int minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        int value = 0;
        std::string problem = integer_problem(text, &value);
        if (!problem.empty()) return problem;
        if (value < minimum)
          return quoted_for_message(text) + " must be >= " + std::to_string(minimum);
        return {};
      },
      "");
}

CLI::Validator integer_in_range(int minimum, int maximum) {
  return CLI::Validator(
      [minimum, maximum](std::string& text) -> std::string {
        int value = 0;
        std::string problem = integer_problem(text, &value);
        if (!problem.empty()) return problem;
        if (value < minimum || value > maximum)
          return quoted_for_message(text) + " must be in [" + std::to_string(minimum) + ", " +
                 std::to_string(maximum) + "]";
        return {};
      },
      "");
}

CLI::Validator number_list(std::size_t count, std::string shape, double max_abs) {
  return CLI::Validator(
      [count, shape, max_abs](std::string& text) -> std::string {
        std::vector<double> values;
        return list_problem(text, count, shape, &values, max_abs);
      },
      "");
}

CLI::Validator coordinate_triple() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::array<int, 3> coordinates{};
        return triple_problem(text, &coordinates);
      },
      "");
}

bool is_name_value(std::string_view text) {
  if (text.empty() || text.find(',') != std::string_view::npos) return false;
  return parse_number(text).status == NumberStatus::not_a_number;
}

CLI::Validator name_or_number_list(std::size_t count, std::string shape, double max_abs) {
  return CLI::Validator(
      [count, shape, max_abs](std::string& text) -> std::string {
        if (is_name_value(text)) return {};
        std::vector<double> values;
        return list_problem(text, count, shape, &values, max_abs);
      },
      "");
}

double parse_finite_number(std::string_view text, const std::string& option) {
  double value = 0.0;
  const std::string problem = number_problem(text, &value);
  if (!problem.empty()) throw CLI::ValidationError(option, problem);
  return value;
}

int parse_integer(std::string_view text, const std::string& option) {
  int value = 0;
  const std::string problem = integer_problem(text, &value);
  if (!problem.empty()) throw CLI::ValidationError(option, problem);
  return value;
}

std::vector<double> parse_number_list(std::string_view text, std::size_t count,
                                      const std::string& option) {
  std::vector<double> values;
  const std::string shape = std::to_string(count) + " numbers";
  const std::string problem = list_problem(text, count, shape, &values);
  if (!problem.empty()) throw CLI::ValidationError(option, problem);
  return values;
}

std::array<int, 3> parse_coordinate_triple(std::string_view text, const std::string& option) {
  std::array<int, 3> coordinates{};
  const std::string problem = triple_problem(text, &coordinates);
  if (!problem.empty()) throw CLI::ValidationError(option, problem);
  return coordinates;
}

}  // namespace gwsweep::cli
