#pragma once
// Several output files of one command that appear together or not at all (summarize --compare
// writes FILE and FILE.compare). Each is first written in full under a staging name beside its
// final path; only when every one is written are they renamed into place, one after another,
// and the directories synced. A failure before that point (a compare table that cannot be
// written, a full disk) leaves every final path as it was and removes the staged files.
//
// The renames themselves are one system call each: a crash between two of them (microseconds)
// can leave the first file new and the second old. No POSIX call renames two files at once;
// what this removes is the common case of one table written and the other refused.

#include <string>
#include <vector>

#include "io/output_target.hpp"

namespace gwsweep {

class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  /// Removes the staged files unless commit() succeeded. Never throws.
  ~OutputSet();

  /// Registers `final_target`, which must be a regular file target (streams cannot be staged:
  /// std::invalid_argument), and returns the regular target to write it to now:
  /// "<path>.staged.<pid>" in the same directory.
  OutputTarget stage(const OutputTarget& final_target);

  /// Renames every staged file over its final path, in the order staged, then syncs their
  /// directories. Throws std::runtime_error `NAMED: cannot write: REASON` if a staged file is
  /// missing (it was never written) or a rename fails; the files not yet renamed are removed.
  void commit();

 private:
  struct Entry {
    OutputTarget final_target;
    std::string staged_path;
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace gwsweep
