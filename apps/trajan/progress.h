#pragma once

// Progress of a long run on stderr: a bar with counts and ETA, redrawn in place, when stderr is a terminal; plain
// lines at most every 10 s (and at the end) otherwise, so logs of cluster jobs stay readable.

#include <chrono>
#include <string>

namespace trajan::cli {

class Progress {
 public:
  Progress(std::string label, int total);
  void update(int done, int failed);
  void finish(int done, int failed);

 private:
  std::string line(int done, int failed) const;

  std::string label_;
  int total_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_print_;
  int last_done_ = -1;
};

}  // namespace trajan::cli
