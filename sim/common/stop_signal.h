#pragma once
// Graceful interruption of a run (README "Interrupting a run"): while a StopSignal lives, the
// first SIGINT or SIGTERM is only recorded, so the tick loop can stop at the end of the current
// tick and write every output for the ticks simulated so far; a second one ends the process at
// once with status 128 + signal, writing nothing further (outputs are written atomically, so
// nothing partial is left either). A leaf utility: standard library and POSIX only.

namespace jointsim::sim {

class StopSignal {
 public:
  /// Installs the handlers for SIGINT and SIGTERM (one StopSignal at a time).
  StopSignal();
  /// Restores the handlers that were there before.
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  /// 0 until the first signal arrives, then SIGINT or SIGTERM.
  int received() const;
  /// "SIGINT", "SIGTERM" (else "signal").
  static const char* Name(int signal);
  /// The conventional exit status of a process ended by the signal: 128 + signal.
  static int ExitStatus(int signal) { return 128 + signal; }
};

}  // namespace jointsim::sim
