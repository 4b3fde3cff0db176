// Counts heap bytes in use and their peak by replacing malloc and friends for the whole
// benchmark process (glibc allows replacing them; the real ones are __libc_*). Single-threaded use.
#include <malloc.h>

#include <cerrno>
#include <cstddef>
#include <cstring>

#include "allocation_counter.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
std::size_t inUse = 0, peak = 0;
void added(void* p) {
  if (!p) return;
  inUse += malloc_usable_size(p);
  if (inUse > peak) peak = inUse;
}
void removed(void* p) {
  if (p) inUse -= malloc_usable_size(p);
}
}  // namespace

namespace mesofrac::bench {
std::size_t heapInUse() { return inUse; }
std::size_t heapPeak() { return peak; }
void resetHeapPeak() { peak = inUse; }
}  // namespace mesofrac::bench

extern "C" {
void* malloc(std::size_t n) {
  void* p = __libc_malloc(n);
  added(p);
  return p;
}
void* calloc(std::size_t a, std::size_t b) {
  void* p = __libc_calloc(a, b);
  added(p);
  return p;
}
void* realloc(void* old, std::size_t n) {
  removed(old);
  void* p = __libc_realloc(old, n);
  added(p ? p : (n ? nullptr : nullptr));
  if (!p && n && old) added(old);  // failed realloc keeps the old block
  return p;
}
void free(void* p) {
  removed(p);
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t n) {
  void* p = __libc_memalign(alignment, n);
  added(p);
  return p;
}
void* aligned_alloc(std::size_t alignment, std::size_t n) { return memalign(alignment, n); }
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  void* p = memalign(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}
