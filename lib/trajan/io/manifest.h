#pragma once

// The batch manifest (issue 6): one problem per line, optionally followed by the subcommand and its options,
//
//   problems/arm_a.yaml
//   problems/arm_b.yaml optimise --objective min-time --solver nlopt
//   # comments and blank lines are skipped
//
// Paths are relative to the manifest's directory; words are separated by spaces (no quoting). The subcommand is
// generate (default) or optimise; --output, --summary and --quiet belong to the batch and may not be given.

#include <string>
#include <vector>

namespace trajan::io {

struct BatchEntry {
  std::string problem;                // path as the child process will open it
  std::string command = "generate";   // generate | optimise
  std::vector<std::string> options;   // passed on verbatim
  int line = 0;                       // in the manifest (1-based); 0 for glob matches
};

// Throws InvalidInput naming the manifest, line and word.
std::vector<BatchEntry> parse_manifest(const std::string& text, const std::string& source,
                                       const std::string& base_directory);

// A manifest file, or a glob pattern (it contains *, ? or [) of problem files run with generate, in sorted order.
// A single .yaml / .yml path is a batch of one. Throws InvalidInput when nothing matches or the file is unreadable.
std::vector<BatchEntry> load_batch(const std::string& manifest_or_glob);

}  // namespace trajan::io
