// Stop requests from SIGINT/SIGTERM: the handler only sets a flag; the time
// loop finishes its step, closes every output and exits 130/143.
#pragma once

namespace pf::app {

void install_stop_handlers();
// On a helper thread (the film's drawing thread): SIGINT and SIGTERM go to the time loop's
// threads, not into the middle of a PNG or video write here.
void block_stop_signals_on_this_thread();
// The signal number that asked to stop, or 0.
int stop_requested();
// Exit code for a run stopped by `signal` (128 + signal number).
inline int exit_code_for_signal(int signal) { return 128 + signal; }

}  // namespace pf::app
