#pragma once
// A graceful stop: SIGINT and SIGTERM set a flag that a long run reads between its steps (it
// then finishes the write in progress, writes its summary with "status": "interrupted", and
// the process exits with 128 + the signal). A second signal ends the process at once (the
// handler restores the default action after the first).
namespace ryushi {

/// Installs the handlers for SIGINT and SIGTERM (the command line does, once).
void install_interrupt_handlers();

/// The signal received since the handlers were installed (SIGINT, SIGTERM), or 0.
int interrupt_signal();

/// Sets the flag as a signal would (tests).
void request_interrupt(int signal);

}  // namespace ryushi
