#include "trajan/io/atomic_file.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "trajan/core/interruption.h"

namespace trajan::io {
namespace {

namespace fs = std::filesystem;

struct TemporaryDirectory {
  fs::path path = fs::temp_directory_path() / ("trajan-atomic-" + std::to_string(::getpid()));
  TemporaryDirectory() { fs::create_directories(path); }
  ~TemporaryDirectory() { fs::remove_all(path); }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_CASE("atomic outputs: all files whole, none after a stop request unless whole on their own, no temporaries",
          "[io][interruption]") {
  const TemporaryDirectory dir;
  AtomicOutputs outputs;
  outputs.add(dir.path / "a.csv", "t,q1\n0,1\n");
  outputs.add(dir.path / "b.csv", "x\n");
  outputs.commit();
  CHECK(read(dir.path / "a.csv") == "t,q1\n0,1\n");
  CHECK(read(dir.path / "b.csv") == "x\n");

  request_stop(SIGTERM);
  AtomicOutputs refused;
  refused.add(dir.path / "c.csv", "never");
  CHECK_THROWS_AS(refused.commit(), Interrupted);
  CHECK_FALSE(fs::exists(dir.path / "c.csv"));
  CHECK(std::string(Interrupted().what()) == "interrupted by SIGTERM");
  AtomicOutputs kept(AtomicOutputs::WhenStopping::kWrite);  // a batch's finished row
  kept.add(dir.path / "row.csv", "0,p.yaml,generate,ok\n");
  kept.commit();
  CHECK(read(dir.path / "row.csv") == "0,p.yaml,generate,ok\n");
  request_stop(0);
  CHECK_FALSE(stop_requested());

  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path)) {
    CHECK(entry.path().filename().string()[0] != '.');  // no temporary left behind
    ++files;
  }
  CHECK(files == 3);
  // A target that cannot be written: OutputError naming it, and nothing else written.
  AtomicOutputs failing;
  failing.add(dir.path / "d.csv", "d");
  failing.add(dir.path / "missing" / "e.csv", "e");
  CHECK_THROWS_WITH(failing.commit(), Catch::Matchers::Contains("missing/e.csv"));
  CHECK_FALSE(fs::exists(dir.path / "d.csv"));
}

}  // namespace
}  // namespace trajan::io
