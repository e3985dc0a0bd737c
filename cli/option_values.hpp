#pragma once
// Checking and converting option values: numbers with a range, comma lists of numbers, and
// wrench coordinate names. Each check is a CLI11 validator, so a bad value is rejected while
// parsing with a message that names the option (`--mu: 'abc' is not a number`).
//
// Options keep their values as text and are converted with the parse_* functions below rather
// than by CLI11, so that the check and the conversion are one parser (strict, locale-independent,
// correctly rounded) and cannot disagree.

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace gwsweep::cli {

/// Accepts one finite number >= minimum (or > minimum when `strictly_above`).
CLI::Validator finite_number(double minimum, bool strictly_above = false);

/// Accepts one integer >= minimum.
CLI::Validator integer_at_least(int minimum);
/// Accepts one integer in [minimum, maximum].
CLI::Validator integer_in_range(int minimum, int maximum);

/// The most threads any command accepts (--threads): far above any machine's cores, and low
/// enough that OpenMP can create them (100,000 overflowed libgomp's stack).
inline constexpr int kMaxThreads = 1024;

/// Accepts exactly `count` comma-separated finite numbers, each within +-max_abs; `shape` (e.g.
/// "X,Y,Z") is what the message says was expected.
CLI::Validator number_list(std::size_t count, std::string shape,
                           double max_abs = std::numeric_limits<double>::infinity());

/// Accepts one finite number in [lo, hi].
CLI::Validator number_in_range(double lo, double hi);

/// The validators of the physical quantities, each with its range from
/// engine/formats/input_limits.hpp (docs/input-limits.md): --mu, --torsion-length,
/// --torque-scale, --ref, --slice-at, --disturbance.
CLI::Validator mu_value();
CLI::Validator torsion_length_value();
CLI::Validator torque_scale_value();
CLI::Validator reference_point_value();
CLI::Validator slice_values_value();
CLI::Validator disturbance_value();

/// Accepts three distinct wrench coordinate names among fx fy fz tx ty tz, comma-separated.
CLI::Validator coordinate_triple();

/// True when an option value is a NAME (of a disturbance set, say) rather than a list of numbers:
/// not empty, no comma, and not a number by itself. So `D1` and `all` are names, while `5`,
/// `0,0,-1.962,0,0,0` and `0,0,heavy,0,0,0` are (possibly bad) number lists.
bool is_name_value(std::string_view text);

/// Accepts either a name (is_name_value) or exactly `count` comma-separated finite numbers;
/// `shape` is what the message says was expected for the numbers.
CLI::Validator name_or_number_list(std::size_t count, std::string shape,
                                   double max_abs = std::numeric_limits<double>::infinity());

/// The number of a value that finite_number(...) accepted. Throws CLI::ValidationError naming
/// `option` if the text is not a finite number after all.
double parse_finite_number(std::string_view text, const std::string& option);

/// The integer of a value that integer_at_least(...) accepted. Throws CLI::ValidationError naming
/// `option` if the text is not an integer after all.
int parse_integer(std::string_view text, const std::string& option);

/// The numbers of a value that number_list(count, ...) accepted. Throws CLI::ValidationError
/// naming `option` if the text is not such a list after all.
std::vector<double> parse_number_list(std::string_view text, std::size_t count,
                                      const std::string& option);

/// The coordinate indices (gwsweep::WrenchCoord) of a value that coordinate_triple() accepted,
/// sorted increasing. Throws CLI::ValidationError naming `option` on a bad text.
std::array<int, 3> parse_coordinate_triple(std::string_view text, const std::string& option);

}  // namespace gwsweep::cli
