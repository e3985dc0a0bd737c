#include "cli/results_file.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/durable_file.hpp"

namespace gwsweep::cli {

void require_finished_results(const std::string& path) {
  const std::string suffix = PartialFile::partial_path_for("");
  const bool named_partial = path.size() > suffix.size() &&
                             path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  if (named_partial) {
    const std::string final_path = path.substr(0, path.size() - suffix.size());
    throw std::runtime_error(path +
                             ": an unfinished run (no footer yet); finish it with: gwsweep run "
                             "STUDY.toml --out " +
                             final_path + " --resume, then read " + final_path);
  }
  // The error_code forms: a name too long or a permission problem is left to the reader's own
  // message instead of escaping as a filesystem_error here.
  std::error_code absent, partial;
  if (!std::filesystem::exists(path, absent) &&
      std::filesystem::exists(PartialFile::partial_path_for(path), partial)) {
    throw std::runtime_error(
        path + ": not there yet: its run is unfinished (" + PartialFile::partial_path_for(path) +
        " exists); finish it with: gwsweep run STUDY.toml --out " + path + " --resume");
  }
}

}  // namespace gwsweep::cli
