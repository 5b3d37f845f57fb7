// src/app/huge_pages.cpp: a block of 1 MB or more starts on a 2 MB boundary and, where the
// kernel gives transparent huge pages on request, is backed by them once touched.
#include <catch2/catch.hpp>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace {

// The bracketed word of /sys/kernel/mm/transparent_hugepage/enabled ("always [madvise] never").
std::string huge_page_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto open = line.find('['), close = line.find(']');
  return open == std::string::npos || close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

// This process's anonymous memory on huge pages [kB].
long anon_huge_kb() {
  std::ifstream in("/proc/self/smaps_rollup");
  std::string key;
  long kb = 0;
  while (in >> key) {
    if (key == "AnonHugePages:") {
      in >> kb;
      return kb;
    }
  }
  return -1;
}

}  // namespace

TEST_CASE("a large block starts on a 2 MB boundary and is on huge pages where they are given on request", "[app]") {
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  const long before = anon_huge_kb();
  std::vector<double> big(std::size_t{4} << 20);  // 32 MB, touched by its initialisation
  CHECK(reinterpret_cast<std::uintptr_t>(big.data()) % kHugePage == 0);
  std::vector<double> mid(std::size_t{1} << 17);  // 1 MB, the smallest block that is placed so
  CHECK(reinterpret_cast<std::uintptr_t>(mid.data()) % kHugePage == 0);

  const std::string mode = huge_page_mode();
  if (mode != "madvise" && mode != "always") {
    WARN("transparent huge pages are '" << mode << "' here: the backing is not checked");
    return;
  }
  REQUIRE(before >= 0);
  // At least half of the 32 MB: the kernel may fall back to small pages where it finds no free 2 MB.
  CHECK(anon_huge_kb() - before >= 16 * 1024);
}
