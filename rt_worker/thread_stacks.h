#pragma once
// The stack size of every thread the process creates without asking for one (Qt's event-queue,
// D-Bus and pool threads, the recorder, the sweep and fit pools). glibc's default is the stack
// rlimit, 8 MiB; once mlockall(MCL_FUTURE) is in force each new thread's stack is locked and
// resident whole, so five threads held 40 MiB of the window's RSS. The RT thread sizes its own
// stack (PeriodicThread::kStackBytes) and the main thread's is the rlimit's: neither changes.
#include <cstddef>
#include <string>

namespace hil::rt {

inline constexpr std::size_t kDefaultThreadStackBytes = std::size_t{1} << 20;  // 1 MiB

// Sets the default for threads created from now on; "" on success, otherwise why not. In a
// sanitizer build it leaves glibc's default (their instrumentation needs the deeper stacks).
std::string limit_default_thread_stack(std::size_t bytes = kDefaultThreadStackBytes);

// The stack size the calling thread was created with (pthread_getattr_np), 0 if unknown.
std::size_t current_thread_stack_bytes();

}  // namespace hil::rt
