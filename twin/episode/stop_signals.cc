#include "twin/episode/stop_signals.h"

#include <stdexcept>
#include <string>

namespace {

// the handler's only state: written in the handler, read by the loop (lock-free by type)
volatile std::sig_atomic_t g_received = 0;
bool g_installed = false;

}  // namespace

extern "C" {
// async-signal-safe: it only records the first signal
static void DdpTwinOnStopSignal(int signo) {
  if (g_received == 0) g_received = signo;
}
}

namespace ddp::twin {

StopSignals::StopSignals() {
  if (g_installed) throw std::logic_error("StopSignals: one is already installed");
  g_received = 0;
  struct sigaction action {};
  action.sa_handler = DdpTwinOnStopSignal;
  sigemptyset(&action.sa_mask);
  // restarted system calls keep a signal from failing file writes; a second one is fatal
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    sigaction(kSignals[i], nullptr, &previous_[i]);
    if (previous_[i].sa_handler == SIG_IGN) continue;  // nohup and background jobs keep theirs
    sigaction(kSignals[i], &action, nullptr);
  }
  g_installed = true;
}

StopSignals::~StopSignals() {
  for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &previous_[i], nullptr);
  g_installed = false;
}

StopRequested::StopRequested(int signo)
    : std::runtime_error("stopped by " + StopSignals::Name(signo)), signo_(signo) {}

int StopSignals::received() const { return g_received; }

int StopSignals::Received() { return g_installed ? static_cast<int>(g_received) : 0; }

void StopSignals::ThrowIfReceived() {
  if (const int signo = Received(); signo != 0) throw StopRequested(signo);
}

std::optional<std::string> StopSignals::StopReason() const {
  if (g_received == 0) return std::nullopt;
  return "stopped by " + Name(g_received);
}

std::string StopSignals::Name(int signo) {
  switch (signo) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    case SIGQUIT:
      return "SIGQUIT";
    default:
      return "signal " + std::to_string(signo);
  }
}

}  // namespace ddp::twin
