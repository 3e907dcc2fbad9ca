// Exit codes of the tiltwing command line (documented in README.md, docs/run.md and docs/hardening.md).
#pragma once

namespace tiltwing {

enum ExitCode : int {
  kExitOk = 0,            // success
  kExitChecksFailed = 1,  // the run finished but a `checks:` threshold failed
  kExitBadInput = 2,      // invalid usage, scenario, model, plan file or settings
  kExitPlanFailed = 3,    // planning failed: infeasible or not converged
  kExitSimFailed = 4,     // the simulation diverged (NaN state, MuJoCo warning)
  kExitOutputFailed = 5,  // an output could not be written (unwritable folder, full disk)
  kExitPluginFailed = 6,  // a controller plugin failed: not loadable, wrong ABI, a failed create or
                          // step, a non-finite command
  kExitInternal = 10,     // an unexpected internal error (a bug: please report it)
  kExitInterrupted = 130, // stopped by SIGINT; complete artifacts kept, no partial files
};

}  // namespace tiltwing
