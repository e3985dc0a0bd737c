#include "parquet/checkpoint_journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "io/durable_file.hpp"
#include "parquet/parquet_metadata_decoder.hpp"

namespace gwsweep {
namespace {

constexpr std::string_view kMagic = "GWSCKPT2";
constexpr std::size_t kRecordHeaderSize = 8;  // length + CRC
constexpr std::size_t kU64Size = 8;

std::uint32_t crc_of(std::string_view bytes) {
  return static_cast<std::uint32_t>(
      crc32_z(crc32_z(0, nullptr, 0), reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

void append_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

std::uint64_t load_le(std::string_view bytes, std::size_t at, int size) {
  std::uint64_t value = 0;
  for (int i = 0; i < size; ++i) {
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  }
  return value;
}

// Frames `payload` (u64 `number` + `rest`) as a record.
std::string record(std::uint64_t number, std::string_view rest) {
  std::string payload;
  append_le(payload, number, kU64Size);
  payload.append(rest);
  if (payload.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::runtime_error("checkpoint journal: a record of " + std::to_string(payload.size()) +
                             " bytes does not fit its 32-bit length");
  }
  std::string out;
  append_le(out, payload.size(), 4);
  append_le(out, crc_of(payload), 4);
  out.append(payload);
  return out;
}

[[noreturn]] void fail_errno(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": cannot " + what + ": " + std::strerror(errno));
}

}  // namespace

namespace checkpoint_journal {

std::string encode_start(const CheckpointJournalHeader& header) {
  return std::string(kMagic) + record(header.row_group_rows, header.footer);
}

std::string encode_row_group(const parquet_format::RowGroupMetaData& group,
                             std::uint64_t partial_bytes) {
  std::string thrift;
  parquet_format::append_row_group(thrift, group);
  return record(partial_bytes, thrift);
}

}  // namespace checkpoint_journal

CheckpointJournalContents read_checkpoint_journal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the checkpoint journal");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw std::runtime_error(path + ": cannot read the checkpoint journal");
  if (bytes.compare(0, kMagic.size(), kMagic) != 0) {
    throw std::runtime_error(path + ": not a gwsweep checkpoint journal (no " +
                             std::string(kMagic) + " magic)");
  }

  CheckpointJournalContents contents;
  std::size_t pos = kMagic.size();
  // The payload of the next complete record whose CRC matches; none at a torn or damaged tail.
  const auto next_payload = [&](std::string_view& payload) {
    if (bytes.size() - pos < kRecordHeaderSize) return false;
    const std::uint64_t length = load_le(bytes, pos, 4);
    if (length < kU64Size || length > bytes.size() - pos - kRecordHeaderSize) return false;
    payload = std::string_view(bytes).substr(pos + kRecordHeaderSize, length);
    if (crc_of(payload) != load_le(bytes, pos + 4, 4)) return false;
    pos += kRecordHeaderSize + length;
    return true;
  };

  std::string_view payload;
  // The header was written together with the first record by a rename: damage here is not a
  // torn append, and nothing can be resumed without it.
  if (!next_payload(payload)) {
    throw std::runtime_error(path + ": the checkpoint journal's header record is damaged");
  }
  contents.header.row_group_rows = load_le(payload, 0, kU64Size);
  contents.header.footer = std::string(payload.substr(kU64Size));

  for (std::size_t record = 1; next_payload(payload); ++record) {
    const std::string where = path + ": checkpoint record " + std::to_string(record) + " (offset " +
                              std::to_string(pos - payload.size() - 8) + ")";
    const std::uint64_t partial_bytes = load_le(payload, 0, kU64Size);
    parquet_format::RowGroupMetaData group;
    try {
      group = parquet_format::decode_row_group(payload.substr(kU64Size));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    // Row groups follow one another in the partial file: each starts where the last ended.
    if (group.file_offset < 0 ||
        static_cast<std::uint64_t>(group.file_offset) != contents.partial_bytes ||
        partial_bytes <= contents.partial_bytes) {
      throw std::runtime_error(where + ": row group at offset " +
                               std::to_string(group.file_offset) + ", ending at " +
                               std::to_string(partial_bytes) + ", does not follow the previous (" +
                               std::to_string(contents.partial_bytes) + " bytes)");
    }
    contents.row_groups.push_back(std::move(group));
    contents.partial_bytes = partial_bytes;
  }
  contents.valid_bytes = pos;
  contents.ignored_bytes = bytes.size() - pos;
  return contents;
}

CheckpointJournal::~CheckpointJournal() { close(); }

CheckpointJournal::CheckpointJournal(CheckpointJournal&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

CheckpointJournal& CheckpointJournal::operator=(CheckpointJournal&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

void CheckpointJournal::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void CheckpointJournal::open_for_append(const std::string& path) {
  close();
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) fail_errno(path, "open the checkpoint journal");
  path_ = path;
  fd_ = fd;
}

void CheckpointJournal::create(const std::string& path, std::string_view start,
                               std::string_view first_record) {
  std::string contents(start);
  contents.append(first_record);
  write_file_atomically(path, contents);
  open_for_append(path);
}

void CheckpointJournal::reopen(const std::string& path, std::uint64_t valid_bytes) {
  open_for_append(path);
  if (::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0 || ::fdatasync(fd_) != 0) {
    fail_errno(path, "cut the checkpoint journal back");
  }
}

void CheckpointJournal::append(std::string_view record) {
  if (fd_ < 0) throw std::logic_error("checkpoint journal: append() on a closed journal");
  while (!record.empty()) {
    const ssize_t n = ::write(fd_, record.data(), record.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_errno(path_, "append to the checkpoint journal");
    record.remove_prefix(static_cast<std::size_t>(n));
  }
  if (::fdatasync(fd_) != 0) fail_errno(path_, "sync the checkpoint journal");
}

}  // namespace gwsweep
