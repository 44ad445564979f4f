#pragma once
// A clean stop of a training run: SIGINT/SIGTERM (or a test) raise a flag that the loop polls after
// every env step; the loop then writes a checkpoint at the current step and ends. One process-wide
// flag, because a signal handler can reach nothing else.

namespace usc {

void request_stop();
bool stop_requested();
void clear_stop_request();
// SIGINT and SIGTERM call request_stop(); a second SIGINT ends the process at once.
void install_stop_signal_handlers();

}  // namespace usc
