// Telling a memory blow-up from a crash. Under RLIMIT_AS an allocation fails; C++ code then throws
// (caught by the new handler), but C code in Mesa often dereferences the NULL and dies of SIGSEGV.
// alloc_hook.cc interposes malloc, calloc and realloc (forwarding to glibc's own) and tells
// note_allocation_failure() that one failed; once the grade-one child installed its handlers, the
// failure is remembered and the fatal-signal handler reports "out of memory" instead of a crash.
// The hook is its own library (fiatlux_alloc_hook), linked into the fiatlux executable only: the
// seams' libraries, the unit tests and the benchmarks keep glibc's allocator untouched, and in
// the executable a command other than grade-one records nothing (docs/GRADING.md).
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define FIATLUX_GRADE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FIATLUX_GRADE_ASAN 1
#endif
#endif
#ifndef FIATLUX_GRADE_ASAN
#define FIATLUX_GRADE_ASAN 0
#endif

namespace fiatlux::grade {

// Built with AddressSanitizer (FIATLUX_SANITIZE): ASan owns malloc, so nothing is interposed, and
// it reserves terabytes of address space, so an RLIMIT_AS cap cannot apply.
inline constexpr bool kAddressSanitizer = FIATLUX_GRADE_ASAN != 0;

// True once malloc, calloc or realloc returned NULL for a non-zero size in this process after
// install_crash_handlers (the hook linked).
bool allocation_failed();

// Called by the hook on a failed allocation; async-signal-safe, allocates nothing.
void note_allocation_failure();

// For the child: on SIGSEGV, SIGBUS, SIGABRT, SIGFPE or SIGILL (on an alternate stack, so a stack
// overflow is caught too) writes `oom_line` to fd 1 and exits with `oom_exit` when an allocation
// had failed; otherwise the signal takes its default action. Turns the allocation watch on.
void install_crash_handlers(const char* oom_line, int oom_exit);

}  // namespace fiatlux::grade
