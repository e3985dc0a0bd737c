#pragma once
// Internal to gwsweep_engine (includes toml++, which the engine links privately): typed,
// validated access to the keys of a parsed TOML document. Every failure throws InputError
// (engine/formats/input_error.hpp), `FILE:LINE: field 'KEY.PATH': problem`, the line from toml++.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/formats/input_limits.hpp"
#include "engine/formats/toml_checked.hpp"
#include "kernels/wrench.hpp"

namespace gwsweep {

/// Parses TOML text, the only way gwsweep parses TOML: check_toml_text first (UTF-8, the
/// characters toml++ 3.3.0 mishandles), then toml++ with its checks on (toml_checked.hpp). A
/// syntax error is InputError `SOURCE:LINE: invalid TOML: what`.
toml::table parse_toml_text(const std::string& text, const std::filesystem::path& source);

/// `parent.key`, or `key` at the top level.
std::string join_key(std::string_view parent, std::string_view key);

class TomlFields {
 public:
  explicit TomlFields(std::filesystem::path file) : file_(std::move(file)) {}

  const std::filesystem::path& file() const { return file_; }

  /// Throws InputError for `path` at the line where `node` starts (no line when unknown).
  [[noreturn]] void fail(const toml::node& node, std::string_view path,
                         std::string_view problem) const;
  [[noreturn]] void fail_at_line(long line, std::string_view path, std::string_view problem) const;

  /// Rejects every key of `table` not in `allowed`, naming the first (in file order).
  void reject_unknown_keys(const toml::table& table, std::string_view path,
                           std::initializer_list<std::string_view> allowed) const;
  /// The same for a list assembled at run time.
  void reject_unknown_keys(const toml::table& table, std::string_view path,
                           std::span<const std::string_view> allowed) const;

  /// The node at `key`, or a "missing required key" error naming the table's line.
  const toml::node& required(const toml::table& table, std::string_view parent,
                             std::string_view key) const;

  /// Typed views of a node; `path` is the node's own key path.
  const toml::table& as_table(const toml::node& node, std::string_view path) const;
  const toml::array& as_array(const toml::node& node, std::string_view path) const;
  std::string as_string(const toml::node& node, std::string_view path) const;
  bool as_bool(const toml::node& node, std::string_view path) const;
  double as_finite(const toml::node& node, std::string_view path) const;  ///< integer or float
  double as_positive(const toml::node& node, std::string_view path) const;
  double as_non_negative(const toml::node& node, std::string_view path) const;
  /// A number in [lo, hi] (input_limits.hpp), else `must be in [lo, hi], got v`.
  double as_in_range(const toml::node& node, std::string_view path, double lo, double hi) const;
  /// A string naming another input file, relative to this file's folder, checked to be a readable
  /// regular file (unreadable_file_reason): else `FILE:LINE: field 'PATH': REASON: NAMED_PATH`.
  std::filesystem::path as_readable_file(const toml::node& node, std::string_view path) const;
  /// 3 finite numbers, each within +-max_abs (by default a coordinate's limit, in mm).
  Vec3 as_vec3(const toml::node& node, std::string_view path,
               double max_abs = input_limits::kMaxCoordinateMm) const;

  /// Keys of `table` sorted by where they appear in the file (toml++ iterates by name).
  static std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order(
      const toml::table& table);

 private:
  std::filesystem::path file_;
};

}  // namespace gwsweep
