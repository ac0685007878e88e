// Running programs as child processes for end-to-end tests that kill them or run them under
// mpirun: spawned in their own process group, bounded in time, with stdout and stderr in files.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <optional>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace sightline::testing {

struct ProcessResult {
  int status = -1;  // exit status, or 128 + signal
  bool timed_out = false;
  std::string out, err;
};

inline std::string read_whole_file(const std::filesystem::path& path) {
  std::stringstream s;
  s << std::ifstream(path, std::ios::binary).rdbuf();
  return s.str();
}

// Starts argv[0] (a path) with stdout and stderr going to the files; -1 when it cannot start.
inline pid_t spawn_process(const std::vector<std::string>& args, const std::filesystem::path& out,
                           const std::filesystem::path& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);  // no stdin, as in CI
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group: a timeout kills everything it started
  std::vector<char*> argv;
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return rc == 0 ? pid : -1;
}

std::vector<pid_t> child_processes(pid_t parent);

// Waits for the child; after `timeout` kills it, its process group and its children (mpirun puts
// each rank in a group of its own), and says so.
inline ProcessResult wait_process(pid_t pid, std::chrono::milliseconds timeout) {
  ProcessResult r;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return r;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      for (const pid_t child : child_processes(pid)) {
        ::kill(-child, SIGKILL);
        ::kill(child, SIGKILL);
      }
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timed_out = true;
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

inline ProcessResult run_process(const std::vector<std::string>& args, const std::filesystem::path& scratch,
                                 std::chrono::milliseconds timeout = std::chrono::seconds(120)) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const pid_t pid = spawn_process(args, out, err);
  if (pid < 0) return {};
  ProcessResult r = wait_process(pid, timeout);
  r.out = read_whole_file(out);
  r.err = read_whole_file(err);
  return r;
}

// The direct children of a process (from /proc).
inline std::vector<pid_t> child_processes(pid_t parent) {
  std::vector<pid_t> children;
  DIR* proc = ::opendir("/proc");
  if (!proc) return children;
  while (const dirent* entry = ::readdir(proc)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(entry->d_name));
    if (pid <= 0) continue;
    std::ifstream stat(std::string("/proc/") + entry->d_name + "/stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t close = line.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) children.push_back(pid);
  }
  ::closedir(proc);
  return children;
}

// The value of an environment variable of another process, or nullopt.
inline std::optional<std::string> environment_of(pid_t pid, const std::string& name) {
  const std::string all = read_whole_file("/proc/" + std::to_string(pid) + "/environ");
  std::size_t at = 0;
  while (at < all.size()) {
    const std::size_t end = all.find('\0', at);
    const std::string entry = all.substr(at, end - at);
    if (entry.starts_with(name + "=")) return entry.substr(name.size() + 1);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return std::nullopt;
}

}  // namespace sightline::testing
