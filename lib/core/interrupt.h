// SIGINT becomes a flag that long stages poll; a second SIGINT kills at once.
#pragma once

namespace csi::core {

void InstallInterruptHandler();
bool InterruptRequested();
// Throws InterruptedError (exit 130) once SIGINT arrived; call between work units.
void ThrowIfInterrupted();
// For tests: raise or clear the flag without a signal.
void SetInterruptRequested(bool requested);

}  // namespace csi::core
