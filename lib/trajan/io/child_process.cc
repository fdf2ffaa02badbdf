#include "trajan/io/child_process.h"

#include <fcntl.h>
#include <cerrno>
#include <spawn.h>
#include <sys/wait.h>

#include <csignal>
#include <mutex>
#include <set>

extern char** environ;

namespace trajan::io {
namespace {

std::mutex running_mutex;
std::set<pid_t> running;  // children started and not yet reaped

}  // namespace

void signal_running_children(int signal) {
  const std::lock_guard<std::mutex> lock(running_mutex);
  for (pid_t pid : running) ::kill(pid, signal);
}

int run_process(const std::vector<std::string>& argv, const std::filesystem::path& output, int* signal) {
  if (signal) *signal = 0;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> args = argv;
  std::vector<char*> pointers;
  for (std::string& a : args) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  pid_t pid = 0;
  int spawned = 0;
  {
    const std::lock_guard<std::mutex> lock(running_mutex);  // registered before a signal could be passed on
    spawned = posix_spawnp(&pid, pointers[0], &actions, nullptr, pointers.data(), environ);
    if (spawned == 0) running.insert(pid);
  }
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  int waited = 0;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  {
    const std::lock_guard<std::mutex> lock(running_mutex);
    running.erase(pid);
  }
  if (waited < 0) return -1;
  if (WIFSIGNALED(status)) {
    if (signal) *signal = WTERMSIG(status);
    return 128 + WTERMSIG(status);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace trajan::io
