#pragma once

#include <atomic>

namespace hil::app {

// SIGINT and SIGTERM set a flag (nothing else happens in the handler) that running loops poll,
// so a run stops at a period boundary and still prints its summary and flushes its CSV.
// main() installs them first of all, for every command but the window.
void install_stop_signals();
const std::atomic<bool>& stop_signal_received();

}  // namespace hil::app
