#include "run/host_steal.hpp"

#include <charconv>
#include <fstream>
#include <string>

namespace drumroll {

std::optional<CpuTicks> parse_cpu_ticks(std::string_view proc_stat) {
  const std::string_view line = proc_stat.substr(0, proc_stat.find('\n'));
  if (line.substr(0, 4) != "cpu ") return std::nullopt;
  std::int64_t counts[8];
  std::size_t pos = 4;
  for (std::int64_t& c : counts) {
    while (pos < line.size() && line[pos] == ' ') ++pos;
    const auto [end, ec] = std::from_chars(line.data() + pos, line.data() + line.size(), c);
    if (ec != std::errc() || c < 0) return std::nullopt;
    pos = static_cast<std::size_t>(end - line.data());
  }
  CpuTicks t;
  t.steal = counts[7];
  for (std::int64_t c : counts) t.total += c;
  return t;
}

std::optional<CpuTicks> read_cpu_ticks() {
  std::ifstream f("/proc/stat");
  if (!f) return std::nullopt;
  std::string first;
  std::getline(f, first);
  return parse_cpu_ticks(first);
}

std::optional<double> steal_share(const std::optional<CpuTicks>& before, const std::optional<CpuTicks>& after) {
  if (!before || !after) return std::nullopt;
  const std::int64_t total = after->total - before->total, steal = after->steal - before->steal;
  if (total <= 0 || steal < 0) return std::nullopt;
  return static_cast<double>(steal) / static_cast<double>(total);
}

}  // namespace drumroll
