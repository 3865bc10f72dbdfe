// BigBuffer: std::vector storage for large maps (textures, spectra per texel) mapped straight
// from the kernel with transparent huge pages, so filling a 1024² × 41-band map takes a few
// hundred page faults instead of ~40 000 (which cost half of a material read on this VM).
#pragma once
#include <sys/mman.h>

#include <cstddef>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace spax {

template <typename T>
class BigAllocator {
  static_assert(std::is_trivially_destructible_v<T>, "BigAllocator holds plain numbers");

public:
  using value_type = T;
  BigAllocator() = default;
  template <typename U>
  BigAllocator(const BigAllocator<U>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) {
      void* p = ::operator new(bytes);
      return static_cast<T*>(p);
    }
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    ::madvise(p, bytes, MADV_HUGEPAGE);  // a hint; fewer faults where the kernel allows it
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) ::operator delete(p);
    else ::munmap(p, bytes);
  }
  friend bool operator==(const BigAllocator&, const BigAllocator&) { return true; }

private:
  static constexpr std::size_t kThreshold = std::size_t(1) << 20;
};

template <typename T>
using BigBuffer = std::vector<T, BigAllocator<T>>;

}  // namespace spax
