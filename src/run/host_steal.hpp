#pragma once
// The share of the machine's CPU time that the hypervisor gave to other guests ("steal"), from
// the cpu line of /proc/stat. On a shared VM it explains a slow spell that no change of code
// does. Progress lines and summary.json report it where /proc/stat exists.
#include <cstdint>
#include <optional>
#include <string_view>

namespace drumroll {

// Cumulative ticks of all CPUs: those stolen, and all of user to steal (guest time is inside user).
struct CpuTicks {
  std::int64_t steal = 0, total = 0;
};

// From the text of /proc/stat: its first line, "cpu  user nice system idle iowait irq softirq
// steal ...". Nothing if that line is missing or has fewer than eight counts (a kernel without
// steal accounting).
std::optional<CpuTicks> parse_cpu_ticks(std::string_view proc_stat);
// /proc/stat now; nothing where it cannot be read.
std::optional<CpuTicks> read_cpu_ticks();
// The stolen share of the ticks between two readings, in [0, 1]; nothing if either reading is
// missing or no tick passed.
std::optional<double> steal_share(const std::optional<CpuTicks>& before, const std::optional<CpuTicks>& after);

}  // namespace drumroll
