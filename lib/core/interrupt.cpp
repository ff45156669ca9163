#include "core/interrupt.h"

#include <csignal>

#include "core/error.h"

namespace csi::core {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void HandleSigint(int) {
  g_interrupted = 1;
  // The second Ctrl-C must not wait for the stage to notice the first one.
  std::signal(SIGINT, SIG_DFL);
}
}  // namespace

void InstallInterruptHandler() { std::signal(SIGINT, HandleSigint); }
bool InterruptRequested() { return g_interrupted != 0; }
void SetInterruptRequested(bool requested) { g_interrupted = requested ? 1 : 0; }

void ThrowIfInterrupted() {
  if (g_interrupted) throw InterruptedError("interrupted", "the partial result was not written");
}

}  // namespace csi::core
