// Exit codes of the tiltwing command line (documented in README.md and docs/exit-codes.md).
#pragma once

namespace tiltwing {

enum ExitCode : int {
  kExitOk = 0,            // success
  kExitChecksFailed = 1,  // the run finished but a `checks:` threshold failed
  kExitBadInput = 2,      // invalid usage, scenario, model, plan file or settings
  kExitPlanFailed = 3,    // planning failed: infeasible or not converged
  kExitSimFailed = 4,     // the simulation diverged (NaN state, MuJoCo warning)
  kExitOutputFailed = 5,  // an output could not be written (unwritable folder, full disk)
  kExitInternal = 10,     // an unexpected internal error (a bug: please report it)
  kExitInterrupted = 130, // stopped by SIGINT; complete artifacts kept, no partial files
};

}  // namespace tiltwing
