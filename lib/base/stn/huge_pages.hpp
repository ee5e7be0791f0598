#pragma once
/// Transparent huge pages for the big arrays: random access over hundreds of megabytes (the
/// CSR graph, the arrays of Bellman-Ford) misses the TLB far less, and filling them takes 512
/// times fewer page faults. A hint only: where the kernel has THP off, nothing changes.

#include <cstddef>
#include <vector>

namespace stn {

/// Advises huge pages for the whole 2 MB pages inside [data, data + bytes). Only worth it
/// (and only done) for regions of several megabytes that nothing has touched yet.
void advise_huge_pages(const void* data, std::size_t bytes);

/// `v` (a vector or a string) with room for `n` elements, its storage advised before anything
/// touches it.
template <typename Contiguous>
void reserve_huge(Contiguous& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(*v.data()));
}

/// `v` as `n` copies of `value`, in storage advised before it is filled.
template <typename T>
void assign_huge(std::vector<T>& v, std::size_t n, const T& value) {
  if (v.capacity() < n) std::vector<T>().swap(v);
  reserve_huge(v, n);
  v.assign(n, value);
}

}  // namespace stn
