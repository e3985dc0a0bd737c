#pragma once
// Where an output named on the command line (`--out`) really goes, decided before any work
// starts. Only a regular file (or a name that does not exist yet) is written atomically, by
// renaming a finished temporary over it; renaming over anything else would destroy it (as root,
// `--out /dev/null` would replace the system's /dev/null with a regular file). Character devices,
// FIFOs and "-" (standard output) are written straight, in one pass, without a temporary.

#include <string>

namespace gwsweep {

enum class OutputKind {
  regular_file,     ///< a regular file or a new name: written atomically (temporary + rename)
  stream,           ///< a character device or FIFO: opened for writing and written straight
  standard_output,  ///< "-": written to file descriptor 1
};

struct OutputTarget {
  OutputKind kind = OutputKind::regular_file;
  /// What the user named ("-" for standard output): used in messages.
  std::string named;
  /// The path actually written: `named`, or the final target of a symlink chain (so the
  /// symlink stays a symlink and its target gets the new contents).
  std::string path;

  bool is_regular() const { return kind == OutputKind::regular_file; }
};

/// A target known to be a regular file (or a new one) at `path`, unchecked: for paths the
/// program chose itself (tests, temporary files).
inline OutputTarget regular_file_target(const std::string& path) {
  return {OutputKind::regular_file, path, path};
}

/// Classifies `named` and checks that it can be written, without changing anything on disk:
/// - "-": standard output;
/// - a symlink is followed to its final target, which the rules below then apply to (a dangling
///   symlink names the file to create);
/// - a regular file or a name that does not exist: its directory must exist and accept a new
///   file (checked by creating and removing an empty probe file there);
/// - a character device or FIFO: must be openable for writing (a FIFO is checked for existence
///   only: opening it would wait for a reader);
/// - a directory, block device, socket, symlink loop, or a missing directory: std::runtime_error
///   with the message `NAMED: cannot write: REASON`.
OutputTarget resolve_output_target(const std::string& named);

}  // namespace gwsweep
