#include "jobs/study_shards.hpp"

#include <charconv>
#include <limits>
#include <stdexcept>

namespace gwsweep {
namespace {

// A decimal number that fills all of `text`, or nullopt.
std::optional<std::uint64_t> decimal(std::string_view text) {
  std::uint64_t value = 0;
  if (text.empty() || text.size() > 19) return std::nullopt;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

const std::string* find_value(const std::vector<KeyValue>& metadata, std::string_view key) {
  for (const KeyValue& kv : metadata)
    if (kv.key == key) return &kv.value;
  return nullptr;
}

}  // namespace

ShardId parse_shard_id(std::string_view text) {
  const std::string quoted = "shard '" + std::string(text) + "': ";
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos)
    throw std::invalid_argument(quoted + "must be K/N, e.g. 3/8 (the third of eight shards)");
  const auto k = decimal(text.substr(0, slash));
  const auto n = decimal(text.substr(slash + 1));
  if (!k || !n) throw std::invalid_argument(quoted + "K and N must be whole numbers, as in 3/8");
  if (*n < 1 || *n > kMaxShards)
    throw std::invalid_argument(quoted + "N must be in [1, " + std::to_string(kMaxShards) + "]");
  if (*k < 1 || *k > *n)
    throw std::invalid_argument(quoted + "K must be in [1, N] (shards are numbered from 1)");
  return {*k, *n};
}

std::string shard_id_text(const ShardId& id) {
  return std::to_string(id.k) + "/" + std::to_string(id.n);
}

SampleRange shard_sample_range(std::uint64_t total, std::uint64_t row_group_rows, ShardId id) {
  if (row_group_rows == 0) throw std::invalid_argument("row_group_rows must be > 0");
  if (id.n == 0 || id.k < 1 || id.k > id.n) throw std::invalid_argument("bad shard id");
  const std::uint64_t groups = total / row_group_rows + (total % row_group_rows != 0 ? 1 : 0);
  // groups * k in 128 bits: it may pass 2^64 even though the quotient fits.
  const auto boundary = [&](std::uint64_t k) {
    const unsigned __int128 g = static_cast<unsigned __int128>(groups) * k / id.n;
    return static_cast<std::uint64_t>(g);
  };
  const std::uint64_t first_group = boundary(id.k - 1), end_group = boundary(id.k);
  const auto to_sample = [&](std::uint64_t group) {
    const unsigned __int128 s = static_cast<unsigned __int128>(group) * row_group_rows;
    return s > total ? total : static_cast<std::uint64_t>(s);
  };
  return {to_sample(first_group), to_sample(end_group)};
}

std::vector<KeyValue> shard_key_value_metadata(ShardId id, SampleRange range,
                                               std::uint64_t row_group_rows) {
  return {
      {std::string(kShardKey), shard_id_text(id)},
      {std::string(kShardSamplesKey),
       std::to_string(range.first) + "-" + std::to_string(range.end)},
      {std::string(kShardRowGroupRowsKey), std::to_string(row_group_rows)},
  };
}

bool is_shard_key(std::string_view key) {
  return key == kShardKey || key == kShardSamplesKey || key == kShardRowGroupRowsKey;
}

std::optional<ShardInfo> read_shard_info(const std::vector<KeyValue>& metadata,
                                         const std::string& path) {
  const std::string* id_text = find_value(metadata, kShardKey);
  if (id_text == nullptr) return std::nullopt;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": damaged shard metadata: " + what);
  };
  ShardInfo info;
  try {
    info.id = parse_shard_id(*id_text);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  const std::string* samples = find_value(metadata, kShardSamplesKey);
  const std::string* rows = find_value(metadata, kShardRowGroupRowsKey);
  const std::string* total = find_value(metadata, "gwsweep.total_samples");
  if (samples == nullptr || rows == nullptr || total == nullptr)
    fail(
        "gwsweep.shard without gwsweep.shard_samples, gwsweep.row_group_rows or "
        "gwsweep.total_samples");
  const std::size_t dash = samples->find('-');
  const auto first = decimal(std::string_view(*samples).substr(0, dash));
  const auto end = dash == std::string::npos ? std::nullopt
                                             : decimal(std::string_view(*samples).substr(dash + 1));
  const auto group_rows = decimal(*rows);
  const auto total_samples = decimal(*total);
  if (!first || !end || !group_rows || *group_rows == 0 || !total_samples)
    fail("gwsweep.shard_samples, gwsweep.row_group_rows or gwsweep.total_samples is not a number");
  info.range = {*first, *end};
  info.row_group_rows = *group_rows;
  info.total_samples = *total_samples;
  if (!(info.range == shard_sample_range(info.total_samples, info.row_group_rows, info.id)))
    fail("samples " + *samples + " are not shard " + *id_text + " of " + *total + " samples");
  return info;
}

}  // namespace gwsweep
