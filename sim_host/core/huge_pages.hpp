// An allocator for the simulator's large grids (the dirt field) that asks
// the kernel for transparent huge pages. The dirt cameras and the cleaning
// head of every robot read a few dozen cells a tick, each cell on another
// row of a grid whose rows are kilobytes apart, so with 4 KiB pages nearly
// every read needs its own TLB entry: at 1000 robots (a 32 M-cell field,
// 128 MB) the profile showed those loads as most of the dirt cameras' and
// the cleaning's time. With 2 MiB pages the whole field fits the TLB.
//
// Only where memory sits changes, never what it holds: values, and so the
// runs, are the same. Where the kernel gives no huge pages (THP "never",
// another OS) the advice is ignored and memory is ordinary.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace swarmhh::sim {

// The huge page size this advice targets (x86-64 and AArch64 with 4 KiB base pages).
inline constexpr size_t kHugePageBytes = size_t{2} << 20;

template <typename T>
class HugePageAllocator {
public:
    using value_type = T;
    HugePageAllocator() noexcept = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U> &) noexcept {}

    T *allocate(size_t n)
    {
        if (n > static_cast<size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
        const size_t bytes = n * sizeof(T);
        if (bytes < kHugePageBytes) return static_cast<T *>(::operator new(bytes));
        // Whole huge pages, aligned to one, so none is shared with other data.
        const size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
        void *p = std::aligned_alloc(kHugePageBytes, rounded);
        if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        (void)madvise(p, rounded, MADV_HUGEPAGE);  // advice: failure leaves ordinary pages
#endif
        return static_cast<T *>(p);
    }
    void deallocate(T *p, size_t n) noexcept
    {
        if (n * sizeof(T) < kHugePageBytes) ::operator delete(p);
        else std::free(p);
    }

    template <typename U>
    bool operator==(const HugePageAllocator<U> &) const noexcept { return true; }
    template <typename U>
    bool operator!=(const HugePageAllocator<U> &) const noexcept { return false; }
};

}  // namespace swarmhh::sim
