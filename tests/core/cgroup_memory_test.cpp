// The cgroup memory reader (core/cgroup_memory.hpp) on fixture trees written here (a fake
// /proc/self/cgroup, mountinfo and cgroup files, v2 and v1, as a Slurm job, a container and a
// systemd slice show them), and, where the machine lets the test make a cgroup, on the real kernel:
// a child process in a 2 GiB cgroup gets 80% of what that cgroup leaves as its default budget.
#include "core/cgroup_memory.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <optional>
#include <poll.h>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <sightline/error.hpp>

#include "core/memory_budget.hpp"

namespace sightline {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20, kGiB = std::uint64_t{1} << 30;
constexpr const char* kV1Unlimited = "9223372036854771712";  // what v1 shows for no limit

// A fixture tree in a fresh temporary directory, removed afterwards.
class FixtureTree {
 public:
  explicit FixtureTree(const std::string& name)
      : root_(fs::temp_directory_path() /
              fmt::format("sightline_cgroup_{}_{}_{}", name, ::getpid(), ::testing::UnitTest::GetInstance()->random_seed())) {
    fs::remove_all(root_);
  }
  ~FixtureTree() { fs::remove_all(root_); }
  FixtureTree(const FixtureTree&) = delete;
  FixtureTree& operator=(const FixtureTree&) = delete;

  const fs::path& root() const { return root_; }

  void write(const std::string& relative, const std::string& text) const {
    const fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
  }
  // A cgroup level's files (v2 names when `v2`); an empty `stat` writes no memory.stat.
  void level(const std::string& dir, const std::string& limit, std::uint64_t usage, bool v2, const std::string& stat = {}) const {
    write(dir + (v2 ? "/memory.max" : "/memory.limit_in_bytes"), limit + "\n");
    write(dir + (v2 ? "/memory.current" : "/memory.usage_in_bytes"), std::to_string(usage) + "\n");
    if (!stat.empty()) write(dir + "/memory.stat", stat);
  }

 private:
  fs::path root_;
};

// The mountinfo lines of a typical v2 system: other mounts around the cgroup2 one, optional fields.
const char* const kV2Mountinfo =
    "22 28 0:21 / /sys rw,nosuid,nodev,noexec,relatime shared:7 - sysfs sysfs rw\n"
    "28 1 254:1 / / rw,relatime shared:1 - ext4 /dev/vda1 rw,errors=remount-ro\n"
    "35 22 0:30 / /sys/fs/cgroup rw,nosuid,nodev,noexec,relatime shared:9 - cgroup2 cgroup2 "
    "rw,nsdelegate,memory_recursiveprot\n"
    "40 28 0:35 / /mnt/with\\040space rw,relatime shared:20 - tmpfs tmpfs rw\n";

TEST(CgroupMemory, V2NestedLevelsTheLeastRemainderWins) {
  // A Slurm step inside a job: the job's 8 GiB with 6 GiB used leaves less than the step's 4 GiB with 1 GiB.
  const FixtureTree t("v2_nested");
  t.write("proc/self/cgroup", "0::/system.slice/slurmstepd.scope/job_42/step_0/user/task_0\n");
  t.write("proc/self/mountinfo", kV2Mountinfo);
  const std::string c = "sys/fs/cgroup";
  t.write(c + "/cgroup.controllers", "cpuset cpu io memory pids\n");  // the root: no memory.max
  t.level(c + "/system.slice", "max", 9 * kGiB, true);
  t.level(c + "/system.slice/slurmstepd.scope", "max", 7 * kGiB, true);
  t.level(c + "/system.slice/slurmstepd.scope/job_42", std::to_string(8 * kGiB), 6 * kGiB, true);
  t.level(c + "/system.slice/slurmstepd.scope/job_42/step_0", std::to_string(4 * kGiB), 1 * kGiB, true);
  t.level(c + "/system.slice/slurmstepd.scope/job_42/step_0/user", "max", 1 * kGiB, true);
  t.level(c + "/system.slice/slurmstepd.scope/job_42/step_0/user/task_0", "max", 1 * kGiB, true);
  const auto limit = read_cgroup_memory_limit(t.root());
  ASSERT_TRUE(limit.has_value());
  EXPECT_EQ(limit->available_bytes, 2 * kGiB);
  EXPECT_EQ(limit->limit_bytes, 8 * kGiB);
  EXPECT_EQ(limit->usage_bytes, 6 * kGiB);
  EXPECT_EQ(limit->version, 2);
  EXPECT_EQ(limit->level.filename(), "job_42");
  // Once the job frees 3 GiB, the step's own 3 GiB left is the lower.
  t.level(c + "/system.slice/slurmstepd.scope/job_42", std::to_string(8 * kGiB), 3 * kGiB, true);
  EXPECT_EQ(read_cgroup_memory_limit(t.root()).value().available_bytes, 3 * kGiB);
  EXPECT_EQ(read_cgroup_memory_limit(t.root()).value().level.filename(), "step_0");
}

TEST(CgroupMemory, V2MaxAtEveryLevelIsNoLimit) {
  const FixtureTree t("v2_max");
  t.write("proc/self/cgroup", "0::/user.slice/user-1000.slice/session-2.scope\n");
  t.write("proc/self/mountinfo", kV2Mountinfo);
  t.write("sys/fs/cgroup/cgroup.controllers", "memory pids\n");
  t.level("sys/fs/cgroup/user.slice", "max", 3 * kGiB, true);
  t.level("sys/fs/cgroup/user.slice/user-1000.slice", "max", 2 * kGiB, true);
  t.level("sys/fs/cgroup/user.slice/user-1000.slice/session-2.scope", "max", 1 * kGiB, true);
  EXPECT_FALSE(read_cgroup_memory_limit(t.root()).has_value());
}

TEST(CgroupMemory, InactiveFileCacheIsNotCountedAsUsed) {
  // 7 GiB charged of 8, 5 GiB of it inactive page cache (a scene file just read): 6 GiB are left.
  const FixtureTree t("v2_cache");
  t.write("proc/self/cgroup", "0::/job\n");
  t.write("proc/self/mountinfo", kV2Mountinfo);
  t.level("sys/fs/cgroup/job", std::to_string(8 * kGiB), 7 * kGiB, true,
          fmt::format("anon {}\nfile {}\nactive_file {}\ninactive_file {}\n", 1 * kGiB, 6 * kGiB, 1 * kGiB, 5 * kGiB));
  const auto limit = read_cgroup_memory_limit(t.root());
  ASSERT_TRUE(limit.has_value());
  EXPECT_EQ(limit->usage_bytes, 2 * kGiB);
  EXPECT_EQ(limit->available_bytes, 6 * kGiB);
}

TEST(CgroupMemory, ALevelPastItsLimitLeavesNothing) {
  const FixtureTree t("v2_past");
  t.write("proc/self/cgroup", "0::/job\n");
  t.write("proc/self/mountinfo", kV2Mountinfo);
  t.level("sys/fs/cgroup/job", std::to_string(1 * kGiB), 1 * kGiB + 4096, true);
  EXPECT_EQ(read_cgroup_memory_limit(t.root()).value().available_bytes, 0u);
}

TEST(CgroupMemory, V1MemoryHierarchyOfAHybridSystem) {
  // The memory controller on v1 (as on this project's build machine), a v2 mount without it beside.
  const FixtureTree t("v1_hybrid");
  t.write("proc/self/cgroup",
          "9:name=systemd:/docker/abc\n"
          "4:memory:/docker/abc\n"
          "2:cpu,cpuacct:/docker/abc\n"
          "0::/docker/abc\n");
  t.write("proc/self/mountinfo",
          "31 22 0:28 / /sys/fs/cgroup rw,relatime - tmpfs tmpfs rw,mode=755\n"
          "32 31 0:29 / /sys/fs/cgroup/cpu,cpuacct rw,relatime - cgroup cgroup rw,cpu,cpuacct\n"
          "35 31 0:32 / /sys/fs/cgroup/memory rw,relatime shared:15 - cgroup cgroup rw,memory\n"
          "41 31 0:38 / /sys/fs/cgroup/unified rw,relatime - cgroup2 cgroup2 rw\n");
  t.level("sys/fs/cgroup/memory", kV1Unlimited, 20 * kGiB, false);
  t.level("sys/fs/cgroup/memory/docker", std::to_string(16 * kGiB), 3 * kGiB, false);
  // 3.5 GiB charged of 4, 512 MiB inactive cache below it (the hierarchical total counts).
  t.level("sys/fs/cgroup/memory/docker/abc", std::to_string(4 * kGiB), 3 * kGiB + 512 * kMiB, false,
          fmt::format("cache {}\ninactive_file 0\ntotal_cache {}\ntotal_inactive_file {}\n", 0, 600 * kMiB, 512 * kMiB));
  t.write("sys/fs/cgroup/unified/docker/abc/cgroup.procs", "1\n");  // v2 levels without memory files count nothing
  const auto limit = read_cgroup_memory_limit(t.root());
  ASSERT_TRUE(limit.has_value());
  EXPECT_EQ(limit->available_bytes, 1 * kGiB);
  EXPECT_EQ(limit->version, 1);
  EXPECT_EQ(limit->level.filename(), "abc");
  // The huge v1 value at every level is no limit.
  t.level("sys/fs/cgroup/memory/docker", kV1Unlimited, 3 * kGiB, false);
  t.level("sys/fs/cgroup/memory/docker/abc", kV1Unlimited, 3 * kGiB, false);
  EXPECT_FALSE(read_cgroup_memory_limit(t.root()).has_value());
}

TEST(CgroupMemory, V1ContainerSeesItsOwnCgroupAtTheMountPoint) {
  // Docker without a cgroup namespace: the mount's root is the container's cgroup, the path the host's.
  const FixtureTree t("v1_container");
  t.write("proc/self/cgroup", "4:memory:/docker/0123abcd\n");
  t.write("proc/self/mountinfo",
          "600 590 0:32 /docker/0123abcd /sys/fs/cgroup/memory ro,nosuid,nodev,noexec,relatime master:15 - cgroup cgroup "
          "rw,memory\n");
  t.level("sys/fs/cgroup/memory", std::to_string(2 * kGiB), 512 * kMiB, false);
  const auto limit = read_cgroup_memory_limit(t.root());
  ASSERT_TRUE(limit.has_value());
  EXPECT_EQ(limit->available_bytes, 1536 * kMiB);
}

TEST(CgroupMemory, WithoutMountinfoTheUsualLayoutIsRead) {
  const FixtureTree t("usual");
  t.write("proc/self/cgroup", "0::/user.slice\n");
  t.write("sys/fs/cgroup/cgroup.controllers", "memory\n");
  t.level("sys/fs/cgroup/user.slice", std::to_string(3 * kGiB), 1 * kGiB, true);
  const auto limit = read_cgroup_memory_limit(t.root());
  ASSERT_TRUE(limit.has_value());
  EXPECT_EQ(limit->available_bytes, 2 * kGiB);
}

TEST(CgroupMemory, NoCgroupInformationIsNoLimitAndTheDefaultIsOfPhysicalMemory) {
  const FixtureTree t("none");
  fs::create_directories(t.root());
  EXPECT_FALSE(read_cgroup_memory_limit(t.root()).has_value());
  t.write("proc/self/cgroup", "0::/\n");  // a cgroup but no hierarchy mounted
  EXPECT_FALSE(read_cgroup_memory_limit(t.root()).has_value());
  EXPECT_EQ(default_memory_budget(16 * kGiB, read_cgroup_memory_limit(t.root()), 0),
            static_cast<std::uint64_t>(0.8 * static_cast<double>(16 * kGiB)));
}

TEST(CgroupMemory, TheDefaultBudgetIsEightyPercentOfTheLeastOfRamAndTheCgroupsRemainder) {
  const auto cgroup = [](std::uint64_t left) { return std::optional<CgroupMemoryLimit>(CgroupMemoryLimit{left, left, 0, {}, 2}); };
  const auto eighty = [](std::uint64_t b) { return static_cast<std::uint64_t>(0.8 * static_cast<double>(b)); };
  EXPECT_EQ(default_memory_budget(16 * kGiB, cgroup(2 * kGiB), 0), eighty(2 * kGiB));
  EXPECT_EQ(default_memory_budget(16 * kGiB, cgroup(64 * kGiB), 0), eighty(16 * kGiB));  // RAM is the ceiling
  // What the default pool holds is added back: it is in the cgroup's usage already.
  EXPECT_EQ(default_memory_budget(16 * kGiB, cgroup(1 * kGiB), 1 * kGiB), eighty(2 * kGiB));
  EXPECT_EQ(default_memory_budget(16 * kGiB, cgroup(15 * kGiB), 4 * kGiB), eighty(16 * kGiB));
}

// The real kernel ------------------------------------------------------------------------------
//
// The fixtures above check the parsing; this checks that the kernel's own files read as the
// fixtures say. The test makes a child cgroup with a 2 GiB limit under this process's own cgroup,
// moves a forked child into it, and the child checks its default budget and a refusal. Where the
// memory controller is on cgroup v2 the child gets memory.max; where it is on a cgroup v1 hierarchy
// (a hybrid system, as this project's build and CI machine: "4:memory:/process_api/<id>") it gets
// memory.limit_in_bytes. Only the child cgroup made here is written to (on v2, also the
// cgroup.subtree_control of its parent, to turn the memory controller on for it, and off again),
// and it is removed whatever the checks find. The test skips where no cgroup can be made (not root,
// a read-only mount, a cgroup too small for 2 GiB to be the limit that counts).

// Writes `text` to a kernel file; "" or the reason it failed.
std::string write_file(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  const ssize_t n = ::write(fd, text.data(), text.size());
  const int error = errno;
  ::close(fd);
  return n == static_cast<ssize_t>(text.size()) ? std::string{} : std::string(std::strerror(error));
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool lists_word(const std::string& text, const std::string& word) {
  std::istringstream in(text);
  for (std::string w; in >> w;)
    if (w == word) return true;
  return false;
}

bool lists_option(const std::string& comma_separated, const std::string& option) {
  std::istringstream in(comma_separated);
  for (std::string o; std::getline(in, o, ',');)
    if (o == option) return true;
  return false;
}

// A cgroup hierarchy's mount: the cgroup seen at the mount point ("/" unless a container's view)
// and the mount point.
struct CgroupMount {
  std::string root, point;
};

// From /proc/self/mountinfo ("id parent major:minor root mount-point options [optional fields] -
// fstype source super-options"): the first cgroup2 mount (`v2`), or the first cgroup v1 mount of
// the memory controller. (core/cgroup_memory.cpp parses this too but does not expose it; cgroup
// mount points hold no characters that mountinfo would escape, so none are unescaped here.)
std::optional<CgroupMount> find_cgroup_mount(bool v2) {
  std::istringstream mounts(read_file("/proc/self/mountinfo"));
  for (std::string line; std::getline(mounts, line);) {
    std::istringstream in(line);
    const std::vector<std::string> f{std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
    for (std::size_t k = 6; k + 1 < f.size(); ++k) {
      if (f[k] != "-") continue;
      const bool v1_memory = f[k + 1] == "cgroup" && k + 3 < f.size() && lists_option(f[k + 3], "memory");
      if (v2 ? f[k + 1] == "cgroup2" : v1_memory) return CgroupMount{f[3], f[4]};
      break;
    }
  }
  return std::nullopt;
}

// This process's cgroup from /proc/self/cgroup ("id:controllers:path"): the v2 one ("0::path"), or
// the memory controller's v1 one ("4:memory:path").
std::optional<std::string> own_cgroup(bool v2) {
  std::istringstream lines(read_file("/proc/self/cgroup"));
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find(':'), second = first == std::string::npos ? first : line.find(':', first + 1);
    if (second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    if (v2 ? line.starts_with("0::") : lists_option(controllers, "memory")) return line.substr(second + 1);
  }
  return std::nullopt;
}

// The directory of cgroup `path` under `mount`; nothing when the mount does not show it.
std::optional<fs::path> cgroup_directory(const CgroupMount& mount, const std::string& path) {
  std::string below;
  if (mount.root == "/") below = path;
  else if (path == mount.root || path.starts_with(mount.root + "/")) below = path.substr(mount.root.size());
  else return std::nullopt;
  if (below.find("..") != std::string::npos) return std::nullopt;
  return fs::path(mount.point) / fs::path(below).relative_path();
}

// A cgroup made for the test with a 2 GiB limit (v2 where the memory controller is on v2, else
// v1), removed (and on v2 the memory controller turned off again where the test turned it on)
// by remove() or when it goes.
class TestCgroup {
 public:
  // "" when made, or why it could not be.
  std::string make() {
    if (::geteuid() != 0) return "not running as root";
    const auto now = cgroup_memory_limit();
    if (physical_memory_bytes() < 4 * kGiB || (now && now->available_bytes < 4 * kGiB))
      return "less than 4 GiB available: a 2 GiB cgroup would not be the limit that counts";
    const std::string v2 = make_v2();
    if (v2.empty()) return {};
    const std::string v1 = make_v1();
    if (v1.empty()) return {};
    return fmt::format("cgroup v2: {}; cgroup v1: {}", v2, v1);
  }

  ~TestCgroup() { remove(); }
  TestCgroup() = default;
  TestCgroup(const TestCgroup&) = delete;
  TestCgroup& operator=(const TestCgroup&) = delete;

  // Removes the cgroup (a failure when it stays). The kernel refuses (EBUSY) while a process is in
  // it: a reaped child may take a moment to leave, so this retries for up to 5 s.
  void remove() {
    if (!dir_.empty()) {
      int error = 0;
      for (int attempt = 0; attempt < 250; ++attempt) {
        error = ::rmdir(dir_.c_str()) == 0 || errno == ENOENT ? 0 : errno;
        if (error != EBUSY) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      if (error != 0) ADD_FAILURE() << "cannot remove the test cgroup " << dir_.string() << ": " << std::strerror(error);
      dir_.clear();
    }
    if (!enabled_in_.empty()) (void)write_file(enabled_in_ / "cgroup.subtree_control", "-memory");
    enabled_in_.clear();
  }

  const fs::path& dir() const { return dir_; }
  int version() const { return version_; }
  // The cgroup's charge: memory.current (v2) or memory.usage_in_bytes (v1).
  fs::path usage_file() const { return dir_ / (version_ == 2 ? "memory.current" : "memory.usage_in_bytes"); }

 private:
  std::string make_v2() {
    const auto mount = find_cgroup_mount(true);
    if (!mount) return "no cgroup v2 mount";
    if (!lists_word(read_file(fs::path(mount->point) / "cgroup.controllers"), "memory"))
      return fmt::format("the mount at {} has no memory controller (a hybrid system keeps it on cgroup v1)", mount->point);
    if (::access(mount->point.c_str(), W_OK) != 0) return fmt::format("the mount at {} is not writable", mount->point);
    const fs::path own_dir = cgroup_directory(*mount, own_cgroup(true).value_or("/")).value_or(fs::path(mount->point));
    // A parent with the memory controller on for its children: this process's cgroup (possible
    // only at the root: v2 keeps processes out of inner cgroups), else the root of the mount.
    std::string reasons;
    for (const fs::path& parent : {own_dir, fs::path(mount->point)}) {
      const bool on = lists_word(read_file(parent / "cgroup.subtree_control"), "memory");
      const std::string error = on ? std::string{} : write_file(parent / "cgroup.subtree_control", "+memory");
      if (!error.empty()) {
        reasons += fmt::format("; cannot turn the memory controller on in {}: {}", parent.string(), error);
        continue;
      }
      if (!on) enabled_in_ = parent;
      return make_child(parent, 2);
    }
    return reasons.substr(2);
  }

  std::string make_v1() {
    const auto mount = find_cgroup_mount(false);
    if (!mount) return "no cgroup v1 mount of the memory controller";
    const auto own = own_cgroup(false);
    if (!own) return "/proc/self/cgroup names no memory cgroup";
    const auto own_dir = cgroup_directory(*mount, *own);
    if (!own_dir) return fmt::format("this process's memory cgroup {} is not under the mount at {}", *own, mount->point);
    return make_child(*own_dir, 1);
  }

  // Makes parent/sightline_memory_test_<pid> with a 2 GiB limit; "" or why not (then nothing is
  // left behind; a directory of that name that was there already is left alone).
  std::string make_child(const fs::path& parent, int version) {
    const fs::path dir = parent / fmt::format("sightline_memory_test_{}", ::getpid());
    if (::mkdir(dir.c_str(), 0755) != 0) return fmt::format("cannot make {}: {}", dir.string(), std::strerror(errno));
    dir_ = dir;
    version_ = version;
    const char* const limit_file = version == 2 ? "memory.max" : "memory.limit_in_bytes";
    if (const std::string e = write_file(dir / limit_file, std::to_string(2 * kGiB)); !e.empty()) {
      remove();
      return fmt::format("cannot set {}/{}: {}", dir.string(), limit_file, e);
    }
    return {};
  }

  fs::path dir_, enabled_in_;
  int version_ = 0;
};

constexpr int kChildCannotJoin = 77;

// The checks in the child, once in the cgroup: "" when they hold, else what went wrong.
std::string check_budget_in_cgroup(const fs::path& usage_file) {
  std::string out;
  const std::uint64_t budget = resolve_memory_budget(0);
  const std::string usage = read_file(usage_file);
  const std::uint64_t current = usage.empty() ? 0 : std::stoull(usage);
  const double lowest = 0.8 * static_cast<double>(2 * kGiB - std::min(2 * kGiB, current)) - 16.0 * kMiB;
  const double highest = 0.8 * static_cast<double>(2 * kGiB) + 1.0 * kMiB;
  if (static_cast<double>(budget) < lowest || static_cast<double>(budget) > highest)
    out += fmt::format("the default budget is {} MiB in a 2 GiB cgroup using {} MiB (expected about {} MiB); ", budget >> 20,
                       current >> 20, static_cast<std::uint64_t>(0.8 * static_cast<double>(2 * kGiB - current)) >> 20);
  try {
    MemoryLedger ledger;
    ledger.reserve(16 * kGiB, "16 GiB in a 2 GiB cgroup");
    out += "16 GiB reserved through a default ledger in a 2 GiB cgroup; ";
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::BudgetExceeded || e.detail().find("more than the") == std::string::npos ||
        e.detail().find("MiB budget") == std::string::npos)
      out += fmt::format("16 GiB refused with the wrong error: {} ({}); ", e.what(), error_kind_name(e.kind()));
  } catch (const std::exception& e) {
    out += fmt::format("16 GiB refused with a non-Sightline error: {}; ", e.what());
  }
  // A frame that does not fit (12288 x 12288: 2.8 GiB of colour, depth and ids) is refused before
  // it is allocated, with the budget message, instead of the kernel killing the process.
  try {
    (void)make_frame(12288, 12288);
    out += "a 12288x12288 frame was made in a 2 GiB cgroup; ";
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::BudgetExceeded || e.detail().find("12288x12288 frame") == std::string::npos ||
        e.detail().find("MiB budget") == std::string::npos)
      out += fmt::format("the 12288x12288 frame refused with the wrong error: {}; ", e.what());
  }
  return out;
}

// In the forked child: joins the cgroup (cgroup.procs, on v1 and v2 alike), runs the checks,
// writes what went wrong to `report`, and exits 0 (all held), 1 (a check failed) or
// kChildCannotJoin. Never returns (no test-framework state may unwind in a forked child).
[[noreturn]] void check_in_child(const TestCgroup& cgroup, int report) {
  std::string out;
  int status = 1;
  try {
    if (const std::string e = write_file(cgroup.dir() / "cgroup.procs", std::to_string(::getpid())); !e.empty()) {
      out = fmt::format("cannot move a process into {}: {}", cgroup.dir().string(), e);
      status = kChildCannotJoin;
    } else {
      out = check_budget_in_cgroup(cgroup.usage_file());
      status = out.empty() ? 0 : 1;
    }
  } catch (const std::exception& e) {
    out += fmt::format("unexpected exception: {}", e.what());
  }
  (void)!::write(report, out.data(), out.size());
  ::_exit(status);
}

struct ChildOutcome {
  std::string report;  // what the child wrote
  bool reaped = false;
  bool killed = false;  // it did not finish in time
  int status = 0;       // waitpid's, when reaped
};

// Reads the child's report and reaps it, killing it when it has not finished within `limit`.
// Returns only once the child is gone, so that its cgroup can be removed.
ChildOutcome wait_for_child(::pid_t child, int report_fd, std::chrono::seconds limit) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + limit;
  const auto ms_left = [&] {
    return std::max<std::int64_t>(0, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
  };
  ChildOutcome out;
  // The report, until the child closes its end (it exits) or the deadline.
  char buffer[512];
  for (;;) {
    ::pollfd p{report_fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(ms_left()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) break;
    const ssize_t n = ::read(report_fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.report.append(buffer, static_cast<std::size_t>(n));
  }
  // Its exit, until the deadline; then SIGKILL, which a process cannot ignore.
  for (;;) {
    const ::pid_t r = ::waitpid(child, &out.status, WNOHANG);
    if (r == child) {
      out.reaped = true;
      return out;
    }
    if (r < 0 && errno != EINTR) return out;
    if (ms_left() == 0) {
      out.killed = ::kill(child, SIGKILL) == 0;
      ::pid_t w;
      while ((w = ::waitpid(child, &out.status, 0)) < 0 && errno == EINTR) {}
      out.reaped = w == child;
      return out;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(CgroupMemory, AProcessInATwoGibibyteCgroupGetsEightyPercentOfWhatItLeaves) {
  TestCgroup cgroup;
  if (const std::string why = cgroup.make(); !why.empty()) GTEST_SKIP() << "cannot make a test cgroup: " << why;
  const std::string which = fmt::format("in the cgroup v{} {}", cgroup.version(), cgroup.dir().string());
  int pipe_fds[2];
  ASSERT_EQ(::pipe2(pipe_fds, O_CLOEXEC), 0) << std::strerror(errno);
  const ::pid_t child = ::fork();
  if (child == 0) {
    ::close(pipe_fds[0]);
    check_in_child(cgroup, pipe_fds[1]);
  }
  const int fork_error = errno;
  ::close(pipe_fds[1]);
  ChildOutcome outcome;
  if (child > 0) outcome = wait_for_child(child, pipe_fds[0], std::chrono::seconds(60));
  ::close(pipe_fds[0]);
  cgroup.remove();  // before the verdict, whatever it is
  ASSERT_GT(child, 0) << "fork: " << std::strerror(fork_error);
  ASSERT_FALSE(outcome.killed) << "the child " << which << " did not finish within 60 s and was killed: " << outcome.report;
  ASSERT_TRUE(outcome.reaped) << "the child " << which << " could not be reaped: " << outcome.report;
  ASSERT_TRUE(WIFEXITED(outcome.status)) << "the child " << which << " did not exit normally: " << outcome.report;
  if (WEXITSTATUS(outcome.status) == kChildCannotJoin) GTEST_SKIP() << outcome.report;
  EXPECT_EQ(WEXITSTATUS(outcome.status), 0) << which << ": " << outcome.report;
}

}  // namespace
}  // namespace sightline
