#include "server/metrics/process_metrics.h"

#include <dirent.h>
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace gyrocomp {
namespace {

// The fields of /proc/self/stat after the command name (which may hold
// spaces, so it is skipped up to its closing parenthesis): fields[0] is
// field 3 of proc(5) ("state").
std::vector<std::string> StatFields() {
  std::ifstream in("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos) return {};
  std::istringstream rest(text.substr(close + 1));
  std::vector<std::string> fields;
  for (std::string field; rest >> field;) fields.push_back(field);
  return fields;
}

// proc(5) field `n` (1-based) as a number.
std::optional<double> StatField(const std::vector<std::string>& fields, int n) {
  const std::size_t i = static_cast<std::size_t>(n - 3);
  if (n < 3 || i >= fields.size()) return std::nullopt;
  return std::strtod(fields[i].c_str(), nullptr);
}

// Seconds since the epoch at boot ("btime" of /proc/stat).
std::optional<double> BootTimeS() {
  std::ifstream in("/proc/stat");
  for (std::string key; in >> key;) {
    if (key == "btime") {
      double btime = 0;
      if (in >> btime) return btime;
      return std::nullopt;
    }
    in.ignore(1 << 20, '\n');
  }
  return std::nullopt;
}

std::optional<double> OpenFds() {
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return std::nullopt;
  double n = 0;
  while (const dirent* entry = readdir(dir)) {
    if (entry->d_name[0] != '.') ++n;
  }
  closedir(dir);
  return n - 1;  // the directory stream's own descriptor
}

void Add(MetricFamilies& out, std::optional<double> value) {
  if (value.has_value()) out.Sample({}, *value);
}

}  // namespace

void AppendProcessMetrics(MetricFamilies& out) {
  const std::vector<std::string> stat = StatFields();
  const double ticks_per_s = static_cast<double>(sysconf(_SC_CLK_TCK));
  const double page_bytes = static_cast<double>(sysconf(_SC_PAGESIZE));
  const std::optional<double> utime = StatField(stat, 14), stime = StatField(stat, 15);
  out.Counter("process_cpu_seconds_total", "Total user and system CPU time spent in seconds.");
  if (utime && stime) out.Sample({}, (*utime + *stime) / ticks_per_s);
  out.Gauge("process_resident_memory_bytes", "Resident memory size in bytes.");
  if (const std::optional<double> rss = StatField(stat, 24)) out.Sample({}, *rss * page_bytes);
  out.Gauge("process_virtual_memory_bytes", "Virtual memory size in bytes.");
  Add(out, StatField(stat, 23));
  out.Gauge("process_open_fds", "Number of open file descriptors.");
  Add(out, OpenFds());
  out.Gauge("process_max_fds", "Maximum number of open file descriptors.");
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    out.Sample({}, static_cast<double>(limit.rlim_cur));
  }
  out.Gauge("process_start_time_seconds", "Start time of the process since unix epoch in seconds.");
  const std::optional<double> start = StatField(stat, 22), boot = BootTimeS();
  if (start && boot) out.Sample({}, *boot + *start / ticks_per_s);
  out.Gauge("process_threads", "Number of OS threads in the process.");
  Add(out, StatField(stat, 20));
}

}  // namespace gyrocomp
