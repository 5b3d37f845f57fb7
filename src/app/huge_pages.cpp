// Every block of 1 MB or more that operator new hands out (the grains' arrays, neighbour lists,
// contact histories) starts on a 2 MB boundary, is a whole number of 2 MB pages long and is
// marked for transparent huge pages before it is touched. A step walks arrays far larger than
// the TLB covers in 4 kB pages, and this machine's kernel gives huge pages only where asked
// (`madvise` mode); asked, the drum's step gets faster with the placement alone (bench/README.md,
// CHANGELOG.md), and results stay bit-identical. Linked into the executables only: a library
// loaded by another program (the Python module) leaves allocation to that program.
#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLarge = kHugePage / 2;

void* allocate(std::size_t n) {
  if (n >= kLarge) {
    const std::size_t rounded = (n + kHugePage - 1) / kHugePage * kHugePage;
    if (void* p = std::aligned_alloc(kHugePage, rounded)) {
      madvise(p, rounded, MADV_HUGEPAGE);  // advice: where huge pages are off, nothing changes
      return p;
    }
  } else if (void* p = std::malloc(n == 0 ? 1 : n)) {
    return p;
  }
  throw std::bad_alloc();
}

}  // namespace

// Both kinds of block come from malloc's family, so free() releases either; the aligned and
// nothrow forms keep their library definitions, which also allocate with malloc's family.
void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
