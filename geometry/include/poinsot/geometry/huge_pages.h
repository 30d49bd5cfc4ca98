#pragma once
/// \file huge_pages.h
/// Big buffers backed by transparent huge pages, for the mesh loader and repair: on these VMs
/// a page fault costs microseconds, and 4 KB pages made a fifth of the time of loading a
/// 1M-triangle mesh.

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace poinsot {

/// gives `v` room for `n` elements and, for a buffer of at least 4 MB, asks the kernel to
/// back it with transparent huge pages (fewer page faults when it is first written). Ignored
/// where transparent huge pages are off.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const std::size_t bytes = n * sizeof(T);
  if (bytes < 2 * huge) return;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(v.data()) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(v.data()) + bytes) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace poinsot
