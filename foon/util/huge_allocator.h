#pragma once
/// An allocator for the large flat arrays of a compact FOON: an array of 4 MiB or more
/// gets memory of its own from the kernel, in transparent huge pages where the system
/// allows them (madvise mode, Debian's default). A million-unit FOON touches hundreds of
/// MiB for the first time as it is read; in 4 KiB pages that is a page fault every 4 KiB,
/// which on a virtual machine costs as much as the parsing.

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <vector>

namespace foon {

template <class T>
struct HugeAllocator {
  using value_type = T;
  static constexpr std::size_t huge = std::size_t{4} << 20;

  HugeAllocator() = default;
  template <class U>
  HugeAllocator(const HugeAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge) return static_cast<T*>(::operator new(bytes));
    void* memory = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED) throw std::bad_alloc();
    ::madvise(memory, bytes, MADV_HUGEPAGE);  // advice: without huge pages it still works
    return static_cast<T*>(memory);
  }
  void deallocate(T* pointer, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge) {
      ::operator delete(pointer);
    } else {
      ::munmap(pointer, bytes);
    }
  }
  template <class U>
  bool operator==(const HugeAllocator<U>&) const noexcept {
    return true;
  }
};

/// A vector of a compact FOON's.
template <class T>
using Array = std::vector<T, HugeAllocator<T>>;

}  // namespace foon
