#pragma once
// The checkpoint journal of a ParquetWriter: an append-only file that records each row group as
// it becomes durable, so a killed run can be resumed (ParquetWriter::resume) at the cost of one
// small record per row group, instead of rewriting the whole footer at every checkpoint (which
// made long studies with small row groups quadratic in their number of row groups).
//
// Layout: the 8 bytes "GWSCKPT2", then records. A record is
//   u32 payload length (little endian) | u32 CRC-32 of the payload (zlib's crc32) | payload
// The first record is the header: u64 row_group_rows, then the writer's footer without row
// groups (FileMetaData: schema, key-value metadata, created_by). Every later record is one row
// group: u64 size of the partial file once that group was written, then the RowGroup struct as
// the footer will hold it (parquet_format::append_row_group).
//
// Durability: the journal is created atomically (a temporary renamed into place) holding the
// header and the first row group, and each later record is appended and fdatasync'ed after the
// partial file itself was synced, so a record never names bytes that are not on disk. A kill
// while appending leaves a torn last record: reading takes the longest prefix of complete
// records whose CRC matches and ignores the rest, and reopen() cuts the rest off before
// appending again.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "parquet/parquet_metadata.hpp"

namespace gwsweep {

/// What the header record holds.
struct CheckpointJournalHeader {
  std::uint64_t row_group_rows = 0;
  std::string footer;  ///< Thrift compact FileMetaData of the file without its row groups
};

/// A journal as read back.
struct CheckpointJournalContents {
  CheckpointJournalHeader header;
  std::vector<parquet_format::RowGroupMetaData> row_groups;  ///< the valid records, in order
  /// The partial file's size after the last valid record's row group ("PAR1" only when none).
  std::uint64_t partial_bytes = parquet_format::kMagicSize;
  std::uint64_t valid_bytes = 0;    ///< journal bytes up to the end of the last valid record
  std::uint64_t ignored_bytes = 0;  ///< bytes after them (a torn record), dropped by reopen()
};

/// The journal's encoding, separate from the file so that tests (and the runner's kill hook)
/// can tear a record at a chosen byte.
namespace checkpoint_journal {
/// The magic number and the header record: how every journal begins.
std::string encode_start(const CheckpointJournalHeader& header);
/// One row-group record. Throws std::runtime_error if the record would exceed 4 GiB.
std::string encode_row_group(const parquet_format::RowGroupMetaData& group,
                             std::uint64_t partial_bytes);
}  // namespace checkpoint_journal

/// Reads the journal at `path`. A torn or damaged tail (a record cut short or whose CRC does not
/// match, and everything after it) is ignored and counted in ignored_bytes. Throws
/// std::runtime_error naming the file when it cannot be read, is not a journal, its header
/// record is damaged, or a record with a valid CRC does not decode or does not continue the
/// previous one (its row group must start where the previous one ended).
CheckpointJournalContents read_checkpoint_journal(const std::string& path);

/// Appends records to a journal. Not copyable; closes the file on destruction.
class CheckpointJournal {
 public:
  CheckpointJournal() = default;
  ~CheckpointJournal();
  CheckpointJournal(CheckpointJournal&& other) noexcept;
  CheckpointJournal& operator=(CheckpointJournal&& other) noexcept;
  CheckpointJournal(const CheckpointJournal&) = delete;
  CheckpointJournal& operator=(const CheckpointJournal&) = delete;

  /// Writes a new journal at `path` atomically (replacing any): `start` (encode_start()) and the
  /// first record, then opens it for appending. Throws std::runtime_error naming the file.
  void create(const std::string& path, std::string_view start, std::string_view first_record);
  /// Opens an existing journal for appending after cutting it to `valid_bytes` (from
  /// read_checkpoint_journal), so a torn record is not followed by new ones.
  void reopen(const std::string& path, std::uint64_t valid_bytes);
  /// Appends `record` (encode_row_group(), or any prefix of it in the kill tests) and syncs it to
  /// disk. Throws std::runtime_error naming the file on a write error.
  void append(std::string_view record);
  /// Closes the file (the journal itself stays).
  void close() noexcept;

  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }

 private:
  void open_for_append(const std::string& path);

  std::string path_;
  int fd_ = -1;
};

}  // namespace gwsweep
