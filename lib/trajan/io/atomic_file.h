#pragma once

// Output files are written whole or not at all (DESIGN.md, "CLI"): each goes to a temporary file in its own
// directory (.<name>.trajan-<pid>-XXXXXX), and only when every one of a command's outputs is complete are they
// renamed into place. Two processes writing the same file leave one complete file of one of them (rename is
// atomic). Temporaries of processes that no longer exist (a SIGKILL, a power cut) are removed by the next write of
// the same target.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace trajan::io {

// A file system failure (cannot create, write or rename); its message names the path and the system's reason.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

class AtomicOutputs {
 public:
  // Results of a run that was asked to stop are not written (interruption.h), unless they are whole on their own
  // (a batch's finished rows, kept for --resume).
  enum class WhenStopping { kRefuse, kWrite };
  explicit AtomicOutputs(WhenStopping when_stopping = WhenStopping::kRefuse) : when_stopping_(when_stopping) {}

  // Queues `content` for `path`. Nothing is written yet.
  void add(std::filesystem::path path, std::string content);
  // Writes every queued file to a temporary beside its target, then renames them all into place, with SIGINT and
  // SIGTERM held back meanwhile. On any failure the temporaries are removed and OutputError is thrown; files renamed
  // before the failure stay (rename is the last step, so this can only happen for a later target on another file
  // system). Throws Interrupted, writing nothing, when a stop was requested (kRefuse).
  void commit();

 private:
  WhenStopping when_stopping_;
  std::vector<std::pair<std::filesystem::path, std::string>> files_;
};

}  // namespace trajan::io
