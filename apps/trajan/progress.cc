#include "progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace trajan::cli {

Progress::Progress(std::string label, int total)
    : label_(std::move(label)),
      total_(total),
      terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

std::string Progress::line(int done, int failed) const {
  std::ostringstream s;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
    s << "\r" << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
      << std::string(static_cast<std::size_t>(kWidth - filled), ' ') << "] ";
  } else {
    s << label_ << ": ";
  }
  s << done << "/" << total_ << " done";
  if (failed > 0) s << ", " << failed << " failed";
  if (done > 0 && done < total_) {
    const double eta = elapsed / done * (total_ - done);
    s << ", ETA " << static_cast<long>(std::lround(eta)) << " s";
  } else if (done == total_) {
    s << " in " << static_cast<long>(std::lround(elapsed)) << " s";
  }
  return s.str();
}

void Progress::update(int done, int failed) {
  if (done == last_done_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!terminal_ && last_done_ >= 0 && now - last_print_ < std::chrono::seconds(10)) return;
  last_done_ = done;
  last_print_ = now;
  std::fputs((line(done, failed) + (terminal_ ? "" : "\n")).c_str(), stderr);
  std::fflush(stderr);
}

void Progress::finish(int done, int failed) {
  std::fputs((line(done, failed) + "\n").c_str(), stderr);
}

}  // namespace trajan::cli
