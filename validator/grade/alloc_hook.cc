// The allocator hook: malloc, calloc and realloc interposed, forwarding to glibc's own, noting a
// NULL result for a non-zero size once the grade-one child turned the watch on (alloc_watch.h).
// Linked into the fiatlux executable alone (its own library, fiatlux_alloc_hook), never into the
// seams' libraries, so a program built on them keeps its allocator. In the executable, a command
// other than grade-one pays one well-predicted branch after a failed allocation, none after a
// successful one (docs/GRADING.md).
#include <csignal>
#include <cstddef>

#include "grade/internal/alloc_watch.h"

#if !FIATLUX_GRADE_ASAN
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);

void* malloc(size_t size) noexcept {
  void* p = __libc_malloc(size);
  if (__builtin_expect(!p, 0) && size) fiatlux::grade::note_allocation_failure();
  return p;
}

void* calloc(size_t n, size_t size) noexcept {
  void* p = __libc_calloc(n, size);
  if (__builtin_expect(!p, 0) && n && size) fiatlux::grade::note_allocation_failure();
  return p;
}

void* realloc(void* ptr, size_t size) noexcept {
  void* p = __libc_realloc(ptr, size);
  if (__builtin_expect(!p, 0) && size) fiatlux::grade::note_allocation_failure();
  return p;
}
}  // extern "C"
#endif  // !FIATLUX_GRADE_ASAN
