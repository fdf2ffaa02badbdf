#include "batch_command.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "batch_merge.h"
#include "batch_rows.h"
#include "exit_codes.h"
#include "progress.h"
#include "trajan/core/error.h"
#include "trajan/core/interruption.h"
#include "trajan/io/atomic_file.h"
#include "trajan/io/child_process.h"
#include "trajan/io/manifest.h"
#include "trajan/io/trajectory_csv.h"

namespace trajan::cli {
namespace {

namespace fs = std::filesystem;

struct BatchOptions {
  std::string input, shard, out;
  int jobs = 1;
  bool resume = false, merge = false;
};

struct Shard {
  int index = 0, count = 1;
};

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || (in >> rest) || s.count < 1 || s.index < 0 ||
      s.index >= s.count) {
    throw InvalidInput("--shard '" + text + "' must be I/N with 0 <= I < N (e.g. --shard $SLURM_ARRAY_TASK_ID/8)");
  }
  return s;
}

// One problem's result, as its row of the batch summary.
struct Result {
  int exit_code = 0;
  std::string profile, duration, max_violation, worst_v, worst_a, worst_j, message;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// The last row of a summary CSV (generate: the only one; optimise: the optimum's), by column name.
void read_summary(const fs::path& path, Result& r) {
  std::ifstream in(path);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  const std::vector<std::string> names = split(header), cells = split(last);
  double worst[3] = {0, 0, 0};
  for (std::size_t c = 0; c < names.size() && c < cells.size(); ++c) {
    if (names[c] == "profile") r.profile = cells[c];
    if (names[c] == "duration") r.duration = cells[c];
    if (names[c] == "max_violation") r.max_violation = cells[c];
    const char* ratios[3] = {"ratio_v", "ratio_a", "ratio_j"};
    for (int q = 0; q < 3; ++q) {
      if (names[c].rfind(ratios[q], 0) == 0) worst[q] = std::max(worst[q], std::stod(cells[c]));
    }
  }
  r.worst_v = io::format_number(worst[0]);
  r.worst_a = io::format_number(worst[1]);
  r.worst_j = io::format_number(worst[2]);
}

// The child's error message: its last line that says "error", else its last line.
std::string error_message(const fs::path& output) {
  std::ifstream in(output);
  std::string line, last, error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.find("error") != std::string::npos || line.find("trajan optimise:") != std::string::npos) error = line;
  }
  std::string m = error.empty() ? last : error;
  for (char& c : m) {
    if (c == '"') c = '\'';
  }
  return m;
}

std::string entry_directory(int index, const io::BatchEntry& e) {
  std::ostringstream name;
  name << std::setw(4) << std::setfill('0') << index << "-" << fs::path(e.problem).stem().string();
  return name.str();
}

Result run_entry(const fs::path& self, const fs::path& dir, const io::BatchEntry& e) {
  fs::create_directories(dir);
  std::vector<std::string> argv{self.string(), e.command, e.problem};
  argv.insert(argv.end(), e.options.begin(), e.options.end());
  for (const std::string& a : {std::string("--output"), (dir / "trajectory.csv").string(), std::string("--summary"),
                               (dir / "summary.csv").string()}) {
    argv.push_back(a);
  }
  if (e.command == "optimise") argv.push_back("--quiet");
  Result r;
  int signal = 0;
  r.exit_code = io::run_process(argv, dir / "output.txt", &signal);
  if (r.exit_code == 0) {
    read_summary(dir / "summary.csv", r);
  } else if (signal != 0) {  // killed from outside (the OOM killer, a SIGKILL): it left no message of its own
    r.message = std::string("killed by SIG") + (sigabbrev_np(signal) ? sigabbrev_np(signal) : "?") + " (signal " +
                std::to_string(signal) + ")";
  } else {
    r.message = r.exit_code < 0 ? "could not start " + self.string() : error_message(dir / "output.txt");
  }
  return r;
}

std::string summary_row(int index, const io::BatchEntry& e, const Result& r) {
  return std::to_string(index) + "," + e.problem + "," + e.command + "," + (r.exit_code == 0 ? "ok" : "error") + "," +
         std::to_string(r.exit_code) + "," + r.profile + "," + r.duration + "," + r.max_violation + "," + r.worst_v +
         "," + r.worst_a + "," + r.worst_j + ",\"" + r.message + "\"\n";
}

// Each finished problem's row is kept in its folder (row.csv, written whole), so that an interrupted batch can
// resume: a row whose index, problem and command match the entry is that entry's result.
std::optional<std::string> finished_row(const fs::path& dir, int index, const io::BatchEntry& e) {
  std::ifstream in(dir / "row.csv");
  std::string row;
  if (!std::getline(in, row)) return std::nullopt;
  if (row.rfind(batch_row_key(index, e), 0) != 0) return std::nullopt;
  return row + "\n";
}

// flock on a file in --out, released by the kernel when the process ends, however it ends (a SIGKILL leaves no stale
// lock). `shared`: held by many at once, but not while anyone holds it exclusively.
class FolderLock {
 public:
  FolderLock(const fs::path& out, const std::string& name, bool shared) {
    const fs::path path = out / name;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw io::OutputError("cannot create " + path.string() + ": " + std::strerror(errno));
    if (::flock(fd_, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
      ::close(fd_);
      throw io::OutputError(out.string() + ": another trajan batch is running into this folder (it holds " +
                            path.string() + "); wait for it, or give another --out");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Held for a batch's run, so that two batches into one --out refuse to interleave their files: a whole batch (or a
// merge) holds the folder alone; the shards of a job array share it, each holding its own shard alone.
struct OutLock {
  OutLock(const fs::path& out, const std::optional<Shard>& shard)
      : folder(out, ".trajan-batch.lock", shard.has_value()) {
    if (shard) own.emplace(out, ".trajan-batch-shard-" + std::to_string(shard->index) + "-of-" +
                                    std::to_string(shard->count) + ".lock", false);
  }
  FolderLock folder;
  std::optional<FolderLock> own;
};

int run(const BatchOptions& o) {
  const Shard shard = o.shard.empty() ? Shard{} : parse_shard(o.shard);
  if (o.jobs < 1) throw InvalidInput("--jobs " + std::to_string(o.jobs) + " must be at least 1");
  const std::vector<io::BatchEntry> all = io::load_batch(o.input);
  if (o.merge) {
    if (!fs::is_directory(o.out)) throw InvalidInput("--out " + o.out + ": no such folder to merge");
    const OutLock lock(o.out, std::nullopt);  // not while a batch still writes into it
    return merge_shards(all, o.out);
  }
  std::vector<int> mine;  // indices into all
  for (int k = 0; k < static_cast<int>(all.size()); ++k) {
    if (k % shard.count == shard.index) mine.push_back(k);
  }
  std::error_code error;
  fs::create_directories(o.out, error);
  if (error) throw io::OutputError(o.out + ": cannot create the directory: " + error.message());
  const OutLock lock(o.out, o.shard.empty() ? std::nullopt : std::optional<Shard>(shard));
  const auto started = std::chrono::steady_clock::now();
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const auto folder = [&](std::size_t j) {
    const int index = mine[j];
    return fs::path(o.out) / entry_directory(index, all[static_cast<std::size_t>(index)]);
  };

  std::vector<std::optional<std::string>> rows(mine.size());
  int resumed = 0;
  for (std::size_t j = 0; o.resume && j < mine.size(); ++j) {
    rows[j] = finished_row(folder(j), mine[j], all[static_cast<std::size_t>(mine[j])]);
    if (rows[j]) ++resumed;
  }
  std::vector<std::size_t> todo;
  for (std::size_t j = 0; j < mine.size(); ++j) {
    if (!rows[j]) todo.push_back(j);
  }
  if (o.resume) std::cout << "batch: " << resumed << " finished problems kept, " << todo.size() << " to run\n";

  std::atomic<int> next{0}, done{0}, failed{0}, idle{0};
  const auto worker = [&] {
    for (int t; !stop_requested() && (t = next++) < static_cast<int>(todo.size());) {
      const std::size_t j = todo[static_cast<std::size_t>(t)];
      const io::BatchEntry& e = all[static_cast<std::size_t>(mine[j])];
      const Result r = run_entry(self, folder(j), e);
      if (stop_requested() && r.exit_code != 0) break;  // stopped with the batch: no result to keep
      rows[j] = summary_row(mine[j], e, r);
      io::AtomicOutputs kept(io::AtomicOutputs::WhenStopping::kWrite);
      kept.add(folder(j) / "row.csv", *rows[j]);
      kept.commit();
      if (r.exit_code != 0) ++failed;
      ++done;
    }
    ++idle;
  };
  Progress progress("batch", static_cast<int>(todo.size()));
  std::vector<std::thread> workers;
  const int count = std::min<int>(o.jobs, static_cast<int>(todo.size()));
  for (int w = 0; w < count; ++w) workers.emplace_back(worker);
  bool forwarded = false;
  while (idle < count) {
    if (stop_requested() && !forwarded) {
      io::signal_running_children(SIGTERM);  // a SIGTERM for the batch alone reaches its problems too
      forwarded = true;
    }
    progress.update(done, failed);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (std::thread& w : workers) w.join();
  progress.finish(done, failed);
  if (stop_requested()) {
    std::cout << "batch: stopped after " << resumed + done << " of " << mine.size()
              << " problems; their rows are kept in their folders, and 'trajan batch ... --resume' runs the rest\n";
    return kFailure;  // run_reporting_errors reports the interruption
  }

  // Rows in manifest order, nothing that depends on --jobs or timing; shard 0 (or an unsharded batch) writes the
  // header, so that the shards' files concatenate into one CSV.
  std::string csv = shard.index == 0 ? kBatchSummaryHeader : "";
  for (const std::optional<std::string>& row : rows) csv += *row;
  const std::string name = o.shard.empty() ? "summary.csv" : shard_summary_name(shard.index, shard.count);
  io::AtomicOutputs outputs;
  outputs.add(fs::path(o.out) / name, csv);
  outputs.commit();
  const auto failures = std::count_if(rows.begin(), rows.end(), [](const auto& row) { return batch_row_failed(*row); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  rusage self_usage{}, children{};
  getrusage(RUSAGE_SELF, &self_usage);
  getrusage(RUSAGE_CHILDREN, &children);  // ru_maxrss: the largest of the problems' processes
  std::cout << "batch: " << mine.size() << " problems (" << failures << " failed), summary "
            << (fs::path(o.out) / name).string() << "\n"
            << "batch: " << done << " run in " << std::setprecision(3) << seconds << " s (" << done / std::max(seconds, 1e-9)
            << " problems/s); peak RSS " << self_usage.ru_maxrss / 1024 << " MB (batch), " << children.ru_maxrss / 1024
            << " MB (largest problem)\n";
  return failures == 0 ? kSuccess : kFailure;
}

}  // namespace

void add_batch_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BatchOptions>();
  CLI::App* cmd = app.add_subcommand("batch", "Run many problems (a manifest or a glob), in parallel, into one summary");
  cmd->add_option("input", o->input, "Manifest (one problem per line, optionally 'optimise OPTIONS'), or a glob such "
                                     "as 'problems/*.yaml'")
      ->required();
  cmd->add_option("-j,--jobs", o->jobs, "Problems run at once (default 1)");
  cmd->add_option("--shard", o->shard, "I/N: only every N-th problem, starting at the I-th (0-based), for job arrays");
  cmd->add_option("--out", o->out, "Output directory: summary CSV and one folder per problem")->required();
  CLI::Option* resume = cmd->add_flag(
      "--resume", o->resume, "Keep the problems an earlier (interrupted) run into the same --out finished, and run the rest");
  cmd->add_flag("--merge", o->merge,
                "Run nothing: merge the shards' summaries in --out (summary-I-of-N.csv) into summary.csv in manifest "
                "order, refusing an incomplete set or one from another run")
      ->excludes("--shard")
      ->excludes("--jobs")
      ->excludes(resume);
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors([&] { return run(*o); }); });
}

}  // namespace trajan::cli
