#pragma once
// How the process locks its memory before a real-time loop starts.
//
// mlockall(MCL_CURRENT | MCL_FUTURE) would page in and lock every mapping whole: in the window
// that is 30 MiB of ICU's data file and about 20 MiB of Qt's libraries the loop never runs (its
// rooms, core/ daq/ rt_worker/, include no Qt: CONTRIBUTING.md), and every later mapping whole
// (8 MiB per thread stack). Instead:
//   1. mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT): what is resident now and whatever is
//      touched from now on stays resident;
//   2. mlock() of every mapping the loop can touch (all but Qt's libraries and plug-ins, ICU's,
//      fonts and shared memory with the display): paged in whole now, so that no page of the
//      loop's code, data, heap or stack is first faulted in by the loop.
// Memory allocated later is locked as it is first touched; the loop allocates nothing and
// touches its own buffers (rings, statistics, stack) before it starts.
#include <string_view>

namespace hil::rt {

// 0 on success, otherwise the errno of the mlockall that was refused (nothing is locked then).
int lock_loop_memory();

// True for a mapping the loop never touches: Qt's libraries and plug-ins, ICU, fonts, memfd
// and /dev shared memory. `path` as /proc/self/maps gives it ("" for anonymous memory).
bool outside_the_loop(std::string_view path);

}  // namespace hil::rt
