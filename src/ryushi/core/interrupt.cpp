#include "ryushi/core/interrupt.hpp"

#include <csignal>

namespace ryushi {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int signal) {
  received = signal;
  std::signal(signal, SIG_DFL);
}

}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int interrupt_signal() { return received; }

void request_interrupt(int signal) { received = signal; }

}  // namespace ryushi
