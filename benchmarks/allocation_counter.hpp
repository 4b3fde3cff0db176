#pragma once
// Heap accounting for benchmarks (see allocation_counter.cpp).
#include <cstddef>

namespace mesofrac::bench {
std::size_t heapInUse();
std::size_t heapPeak();
void resetHeapPeak();
}  // namespace mesofrac::bench
