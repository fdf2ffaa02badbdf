#pragma once

// `trajan batch INPUT --out DIR --merge`: the shards' summaries (DIR/summary-I-of-N.csv, from job-array tasks) as one
// DIR/summary.csv in manifest order, exactly what one unsharded batch writes. Refused, with nothing written, unless
// the set is whole and this run's: one N, every shard 0 .. N-1 present, every row the result of the manifest entry
// with its index (same problem and command) in the shard that index belongs to, every entry exactly once.

#include <filesystem>
#include <vector>

#include "trajan/io/manifest.h"

namespace trajan::cli {

// Returns the exit code: 0 when every problem succeeded, 1 when some failed (their rows say why); InvalidInput
// naming the shard file and row when the set is refused.
int merge_shards(const std::vector<io::BatchEntry>& entries, const std::filesystem::path& out);

}  // namespace trajan::cli
