// Telling a memory blow-up from a crash. Under RLIMIT_AS an allocation fails; C++ code then throws
// (caught by the new handler), but C code in Mesa often dereferences the NULL and dies of SIGSEGV.
// alloc_watch.cc interposes malloc, calloc and realloc (forwarding to glibc's own) to remember that
// one failed; the grade-one child's fatal-signal handler then reports "out of memory" instead of a
// crash. Outside grade-one the wrappers only cost a branch.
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

// True once malloc, calloc or realloc returned NULL for a non-zero size in this process.
bool allocation_failed();

// For the child: on SIGSEGV, SIGBUS, SIGABRT, SIGFPE or SIGILL (on an alternate stack, so a stack
// overflow is caught too) writes `oom_line` to fd 1 and exits with `oom_exit` when an allocation
// had failed; otherwise the signal takes its default action.
void install_crash_handlers(const char* oom_line, int oom_exit);

}  // namespace fiatlux::grade
