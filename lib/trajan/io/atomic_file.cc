#include "trajan/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <pthread.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "trajan/core/interruption.h"

namespace trajan::io {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int error) {
  throw OutputError("cannot " + what + " " + path.string() + ": " + std::strerror(error));
}

// Temporaries are named .<target>.trajan-<pid>-XXXXXX beside their target: hidden, never matched by a result's
// name, and traceable to the process that made them.
std::string temporary_prefix(const std::filesystem::path& path) { return "." + path.filename().string() + ".trajan-"; }

// Removes the temporaries of `path` left by processes that no longer exist (killed by SIGKILL, or by a power cut,
// before they could clean up). Only trajan's own pattern, and only when the pid in the name is gone.
void remove_stale_temporaries(const std::filesystem::path& path) {
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
  const std::string prefix = temporary_prefix(path);
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (pid <= 0 || end == nullptr || *end != '-' || std::strlen(end) != 7) continue;  // "-XXXXXX"
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) std::filesystem::remove(entry.path(), error);
  }
}

// Writes content to a new temporary file in path's directory and returns the temporary's name.
std::filesystem::path write_temporary(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
  remove_stale_temporaries(path);
  std::string name = (directory / (temporary_prefix(path) + std::to_string(::getpid()) + "-XXXXXX")).string();
  const int fd = mkstemp(name.data());
  if (fd < 0) fail("create a temporary file for", path, errno);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      ::unlink(name.c_str());
      fail("write", path, error);
    }
    written += static_cast<std::size_t>(n);
  }
  // mkstemp creates 0600; outputs are ordinary files (0644 less the umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(name.c_str());
    fail("write", path, error);
  }
  return name;
}

// Holds SIGINT and SIGTERM back for its lifetime: a signal arriving meanwhile is delivered after the files are whole.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop, &previous_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

void AtomicOutputs::add(std::filesystem::path path, std::string content) {
  files_.emplace_back(std::move(path), std::move(content));
}

void AtomicOutputs::commit() {
  if (when_stopping_ == WhenStopping::kRefuse && stop_requested()) throw Interrupted();
  const SignalsHeld held;
  std::vector<std::filesystem::path> temporaries;
  try {
    for (const auto& [path, content] : files_) temporaries.push_back(write_temporary(path, content));
  } catch (...) {
    for (const auto& t : temporaries) ::unlink(t.c_str());
    throw;
  }
  for (std::size_t k = 0; k < files_.size(); ++k) {
    if (std::rename(temporaries[k].c_str(), files_[k].first.c_str()) != 0) {
      const int error = errno;
      for (std::size_t j = k; j < temporaries.size(); ++j) ::unlink(temporaries[j].c_str());
      fail("rename a temporary file onto", files_[k].first, error);
    }
  }
  files_.clear();
}

}  // namespace trajan::io
