#pragma once

#include <string>

namespace hil::rt {

// Diagnoses why the kernel refused real-time scheduling or memory locking, reading the process's
// limits (getrlimit) and effective capabilities (/proc/self/status). Called outside the RT loop
// only: these allocate and read files.

// "SCHED_FIFO priority 80 refused: Operation not permitted (EPERM); missing: ...; grant it with
// ..."
std::string explain_sched_fifo_refusal(int error_number, int priority);

// "mlockall(MCL_CURRENT|MCL_FUTURE|MCL_ONFAULT) refused: ...; missing: ...; grant it with ..."
std::string explain_mlockall_refusal(int error_number);

// True when the effective capability set holds `capability` (e.g. CAP_SYS_NICE = 23).
bool has_effective_capability(int capability);

}  // namespace hil::rt
