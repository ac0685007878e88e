// Multi-megabyte buffers that are filled once per frame (the frame's depth, ids and colour, the
// z-buffer's bins). On the virtual machines Sightline runs on, the first touch of every fresh
// 4 KiB page is a kernel fault: 41 MB of fresh 1080p frame took 96 ms to zero here against 2 ms
// once faulted in, so a one-shot render's only frame was ten times a steady one. Transparent huge
// pages, where the kernel offers them on request (the "madvise" setting, Debian's default), make
// the faults 512 times fewer (10 ms for the same 41 MB).
#pragma once

#include <cstddef>
#include <vector>

namespace sightline {

// Below this a buffer is left to malloc as it is (a huge page is 2 MiB).
inline constexpr std::size_t kLargeBufferBytes = std::size_t{4} << 20;

// Asks the kernel to back the whole 4 KiB pages of [data, data + bytes) with huge pages when they
// are first touched. Advisory: does nothing where huge pages are off or unsupported.
void advise_huge_pages(const void* data, std::size_t bytes);

// Faults in the pages of [data, data + bytes) writable, on all the calling arena's threads at once,
// without writing them: the kernel's zeroing of fresh pages is the cost of a first touch, and one
// thread alone does it at a fraction of the machine's bandwidth. Advisory like the above (kernels
// before 5.14 leave the faults to the first write).
void prefault_pages(const void* data, std::size_t bytes);
// The same on the calling thread alone (one that runs beside the work it prepares for).
void prefault_pages_here(const void* data, std::size_t bytes);

// v.resize(n, value), with fresh storage of kLargeBufferBytes or more advised onto huge pages and
// faulted in on every thread before the new elements are first written. Elements kept from v's old
// storage keep their values.
template <class T>
void resize_large(std::vector<T>& v, std::size_t n, const T& value = T()) {
  if (n > v.capacity() && n * sizeof(T) >= kLargeBufferBytes) {
    std::vector<T> fresh;
    fresh.reserve(n);
    advise_huge_pages(fresh.data(), n * sizeof(T));
    prefault_pages(fresh.data(), n * sizeof(T));
    fresh.assign(v.begin(), v.end());
    v.swap(fresh);
  }
  v.resize(n, value);
}

}  // namespace sightline
