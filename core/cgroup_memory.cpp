#include "core/cgroup_memory.hpp"

#include <charconv>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace sightline {
namespace {

namespace fs = std::filesystem;

// A cgroup v1 limit this large is the kernel's "unlimited" (PAGE_COUNTER_MAX pages, rounded).
constexpr std::uint64_t kV1Unlimited = std::uint64_t{1} << 60;

// One cgroup hierarchy's mount, from a line of mountinfo.
struct CgroupMount {
  std::string root;         // the cgroup seen at the mount point ("/" unless a container's view)
  std::string mount_point;  // an absolute path
};

std::optional<std::string> read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);  // kernel files report size 0: read to the end
  if (!in) return std::nullopt;
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) return std::nullopt;
  return text;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::optional<std::uint64_t> parse_number(std::string_view s) {
  s = trim(s);
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

// A file holding one number; nothing when it is missing, unreadable or not a number ("max").
std::optional<std::uint64_t> read_number(const fs::path& path) {
  const auto text = read_text(path);
  return text ? parse_number(*text) : std::nullopt;
}

// The value of `key` in a "key value" file such as memory.stat.
std::optional<std::uint64_t> read_stat(const fs::path& path, std::string_view key) {
  const auto text = read_text(path);
  if (!text) return std::nullopt;
  std::istringstream lines(*text);
  for (std::string line; std::getline(lines, line);) {
    const std::string_view l(line);
    if (l.size() > key.size() && l.starts_with(key) && l[key.size()] == ' ') return parse_number(l.substr(key.size() + 1));
  }
  return std::nullopt;
}

// mountinfo escapes a space, tab, newline and backslash in a path as \ooo (octal).
std::string unescape_octal(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto octal = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '7'; };
    if (s[i] == '\\' && octal(i + 1) && octal(i + 2) && octal(i + 3)) {
      out += static_cast<char>((s[i + 1] - '0') * 64 + (s[i + 2] - '0') * 8 + (s[i + 3] - '0'));
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

bool has_option(std::string_view options, std::string_view name) {
  while (!options.empty()) {
    const auto comma = options.find(',');
    if (options.substr(0, comma) == name) return true;
    if (comma == std::string_view::npos) break;
    options.remove_prefix(comma + 1);
  }
  return false;
}

// The cgroup v2 mounts and the cgroup v1 mounts of the memory controller, from mountinfo lines
// "id parent major:minor root mount-point options [optional fields] - fstype source super-options".
void read_mounts(const fs::path& root, std::vector<CgroupMount>& v2, std::vector<CgroupMount>& v1_memory) {
  const auto text = read_text(root / "proc/self/mountinfo");
  if (!text) return;
  std::istringstream lines(*text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::vector<std::string> fields{std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
    std::size_t dash = 6;
    while (dash < fields.size() && fields[dash] != "-") ++dash;
    if (fields.size() < 5 || dash + 1 >= fields.size()) continue;
    const std::string& fstype = fields[dash + 1];
    const std::string super_options = dash + 3 < fields.size() ? fields[dash + 3] : std::string{};
    CgroupMount mount{unescape_octal(fields[3]), unescape_octal(fields[4])};
    if (fstype == "cgroup2") v2.push_back(std::move(mount));
    else if (fstype == "cgroup" && has_option(super_options, "memory")) v1_memory.push_back(std::move(mount));
  }
}

// Where no mountinfo names a cgroup hierarchy: the usual layout (v2 at /sys/fs/cgroup, or v1's
// memory controller at /sys/fs/cgroup/memory beside a hybrid system's v2 at /sys/fs/cgroup/unified).
void usual_mounts(const fs::path& root, std::vector<CgroupMount>& v2, std::vector<CgroupMount>& v1_memory) {
  std::error_code ec;
  if (fs::exists(root / "sys/fs/cgroup/cgroup.controllers", ec)) v2.push_back({"/", "/sys/fs/cgroup"});
  if (fs::exists(root / "sys/fs/cgroup/unified/cgroup.controllers", ec)) v2.push_back({"/", "/sys/fs/cgroup/unified"});
  if (fs::exists(root / "sys/fs/cgroup/memory/memory.limit_in_bytes", ec)) v1_memory.push_back({"/", "/sys/fs/cgroup/memory"});
}

// The process's cgroup paths from /proc/self/cgroup lines "id:controllers:path": the v2 one
// ("0::path") and the v1 memory controller's ("4:memory:path").
struct ProcessCgroups {
  std::optional<std::string> v2, v1_memory;
};

std::optional<ProcessCgroups> read_process_cgroups(const fs::path& root) {
  const auto text = read_text(root / "proc/self/cgroup");
  if (!text) return std::nullopt;
  ProcessCgroups out;
  std::istringstream lines(*text);
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find(':'), second = first == std::string::npos ? first : line.find(':', first + 1);
    if (second == std::string::npos) continue;
    const std::string_view id = std::string_view(line).substr(0, first);
    const std::string_view controllers = std::string_view(line).substr(first + 1, second - first - 1);
    std::string path(trim(std::string_view(line).substr(second + 1)));
    if (id == "0" && controllers.empty()) out.v2 = std::move(path);
    else if (has_option(controllers, "memory")) out.v1_memory = std::move(path);
  }
  return out;
}

// The mount showing `cgroup_path` (the one with the longest root above it), or the first mount when
// none does (a container's view of the host's path).
const CgroupMount* mount_of(const std::vector<CgroupMount>& mounts, const std::string& cgroup_path) {
  const CgroupMount* best = nullptr;
  for (const CgroupMount& m : mounts) {
    const bool above = m.root == "/" || cgroup_path == m.root || cgroup_path.starts_with(m.root + "/");
    if (above && (!best || m.root.size() > best->root.size())) best = &m;
  }
  return best ? best : (mounts.empty() ? nullptr : &mounts.front());
}

// `p` lexically normal and without a trailing separator, so that parent_path() climbs one level.
fs::path normal_directory(const fs::path& p) {
  fs::path n = p.lexically_normal();
  return !n.has_filename() && n != n.root_path() ? n.parent_path() : n;
}

// The directories from the process's cgroup up to the root of its mount, under `root`.
std::vector<fs::path> levels(const fs::path& root, const CgroupMount& mount, const std::string& cgroup_path) {
  const fs::path top = normal_directory(root / fs::path(mount.mount_point).relative_path());
  std::string below;  // the process's cgroup relative to the mount's root
  if (mount.root == "/") below = cgroup_path;
  else if (cgroup_path.starts_with(mount.root + "/")) below = cgroup_path.substr(mount.root.size());
  fs::path dir = normal_directory(top / fs::path(below).relative_path());
  std::error_code ec;
  const fs::path relative = dir.lexically_relative(top);
  const bool inside = !relative.empty() && *relative.begin() != ".." && below.find("..") == std::string::npos;
  if (!inside || !fs::is_directory(dir, ec)) dir = top;  // a path this view cannot show: the mount's root counts
  std::vector<fs::path> out;
  for (;;) {
    out.push_back(dir);
    if (dir == top || dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return out;
}

struct LevelFiles {
  const char* limit;
  const char* usage;
  const char* inactive_file;   // the hierarchical count in memory.stat
  const char* inactive_local;  // v1's own count, where the hierarchical one is missing
  std::uint64_t unlimited;     // a limit at least this large is no limit
  int version;
};

constexpr LevelFiles kV2Files{"memory.max", "memory.current", "inactive_file", "inactive_file", ~std::uint64_t{0}, 2};
constexpr LevelFiles kV1Files{"memory.limit_in_bytes", "memory.usage_in_bytes", "total_inactive_file", "inactive_file",
                              kV1Unlimited, 1};

// Lowers `best` to the least remainder over the levels that have a limit.
void visit_levels(const std::vector<fs::path>& dirs, const LevelFiles& files, std::optional<CgroupMemoryLimit>& best) {
  for (const fs::path& dir : dirs) {
    const auto limit = read_number(dir / files.limit);  // nothing for "max" and for the root, which has no file
    if (!limit || *limit >= files.unlimited) continue;
    const std::uint64_t charge = read_number(dir / files.usage).value_or(0);
    auto inactive = read_stat(dir / "memory.stat", files.inactive_file);
    if (!inactive) inactive = read_stat(dir / "memory.stat", files.inactive_local);
    const std::uint64_t usage = charge - std::min(charge, inactive.value_or(0));
    const std::uint64_t left = *limit - std::min(*limit, usage);
    if (!best || left < best->available_bytes) best = CgroupMemoryLimit{left, *limit, usage, dir, files.version};
  }
}

}  // namespace

std::optional<CgroupMemoryLimit> read_cgroup_memory_limit(const std::filesystem::path& root) {
  // Find the process's cgroups and the mounts that show them.
  const auto cgroups = read_process_cgroups(root);
  if (!cgroups) return std::nullopt;
  std::vector<CgroupMount> v2, v1_memory;
  read_mounts(root, v2, v1_memory);
  if (v2.empty() && v1_memory.empty()) usual_mounts(root, v2, v1_memory);
  // Every level of both hierarchies: the memory controller is on one of them (its files are missing
  // from the other's directories).
  std::optional<CgroupMemoryLimit> best;
  if (cgroups->v2)
    if (const CgroupMount* m = mount_of(v2, *cgroups->v2)) visit_levels(levels(root, *m, *cgroups->v2), kV2Files, best);
  if (cgroups->v1_memory)
    if (const CgroupMount* m = mount_of(v1_memory, *cgroups->v1_memory))
      visit_levels(levels(root, *m, *cgroups->v1_memory), kV1Files, best);
  return best;
}

std::optional<CgroupMemoryLimit> cgroup_memory_limit() { return read_cgroup_memory_limit("/"); }

}  // namespace sightline
