#include "base/interrupt.hpp"

#include <csignal>
#include <string>

namespace clusterlab {
namespace {

// The one thing the handler does: store the signal's number (a lock-free
// atomic store is async-signal-safe; sig_atomic_t makes it so in C terms).
volatile std::sig_atomic_t g_signal = 0;

extern "C" void recordSignal(int signal)
{
  g_signal = signal;
}

struct sigaction g_previousInt, g_previousTerm;

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("interrupted by ") + (signal == SIGTERM ? "SIGTERM" : "SIGINT") +
                         "; no results written"),
      m_signal(signal)
{
}

Interrupted::Interrupted(int signal, const std::string& message) : std::runtime_error(message), m_signal(signal) {}

InterruptGuard::InterruptGuard()
{
  g_signal = 0;
  struct sigaction action
  {
  };
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = static_cast<int>(SA_RESETHAND | SA_RESTART);
  sigaction(SIGINT, &action, &g_previousInt);
  sigaction(SIGTERM, &action, &g_previousTerm);
}

InterruptGuard::~InterruptGuard()
{
  sigaction(SIGINT, &g_previousInt, nullptr);
  sigaction(SIGTERM, &g_previousTerm, nullptr);
  g_signal = 0;  // a later run, or a stage called without a guard, starts afresh
}

void checkInterrupt()
{
  if(const int signal = g_signal; signal != 0)
    throw Interrupted(signal);
}

void raiseInterruptFlag(int signal)
{
  g_signal = signal;
}

}  // namespace clusterlab
