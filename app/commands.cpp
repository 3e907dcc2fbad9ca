#include "app/commands.h"

#include <iostream>

#include "app/cli.h"
#include "app/exit_codes.h"
#include "eval/yaml_reader.h"
#include "common/atomic_file.h"
#include "common/cancellation.h"
#include "planner/path.h"
#include "planner/plan_csv.h"
#include "planner/planner.h"
#include "sim/aircraft_loader.h"
#include "sim/plugin_controller.h"

namespace tiltwing {

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"plan", "plan a robust minimum-energy transition (paper's Algorithm 1)",
       "tiltwing plan SCENARIO [--out DIR] [--wait]", {{"--out"}, {"--wait"}}, runPlan},
      {"sim", "replay a plan in MuJoCo under a tracking controller, with wind",
       "tiltwing sim SCENARIO [--plan DIR/plan.csv] [--out DIR] [--controller open_loop|tvlqr|plugin|mpc] [--wait]",
       {{"--plan", "--out", "--controller"}, {"--wait"}}, runSim},
      {"run", "the main job: plan, simulate, render video and figures, check thresholds, summarise",
       "tiltwing run SCENARIO [--out DIR] [--controller open_loop|tvlqr|plugin|mpc] [--junit FILE] [--no-video] [--no-figures] [--wait]\n"
       "                      [--camera side|chase|wide] [--width W] [--height H] [--fps N] [--crf N]\n"
       "                      [--speed auto|FACTOR] [--video-seconds S] [--samples N] [--fxaa|--no-fxaa]",
       {{"--out", "--controller", "--junit", "--camera", "--fps", "--width", "--height", "--speed", "--video-seconds",
         "--crf", "--samples"},
        {"--no-video", "--no-figures", "--fxaa", "--no-fxaa", "--wait"}},
       runRun},
      {"batch", "Monte Carlo robustness: fly many gust and model-error samples of one plan, per controller",
       "tiltwing batch SCENARIO [--samples N] [--seed S] [--out DIR] [--threads T] [--controllers open_loop,tvlqr]\n"
       "                        [--first-sample K] [--plan FILE] [--no-figures] [--max-failure-rate R] [--wait]",
       {{"--samples", "--seed", "--out", "--threads", "--controllers", "--first-sample", "--plan", "--max-failure-rate"},
        {"--no-figures", "--wait"}},
       runBatch},
      {"tune", "tune the tvlqr weights with NLopt (derivative-free) on a fixed set of gust samples",
       "tiltwing tune SCENARIO [--samples N] [--seed S] [--out FILE.yaml] [--threads T] [--max-evals N]\n"
       "                       [--algorithm bobyqa|cobyla] [--validation-samples N] [--plan FILE]",
       {{"--samples", "--seed", "--out", "--threads", "--max-evals", "--algorithm", "--validation-samples", "--plan"},
        {}},
       runTune},
  };
  return list;
}

int runGuarded(const Command& cmd, const std::vector<std::string>& args) {
  // asked for help anywhere on the line: the usage, and nothing run
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << "usage: " << cmd.usage << "\n" << cmd.summary << "\n";
      return kExitOk;
    }
  }
  try {
    return cmd.run(CliArgs(args, cmd.options));
  } catch (const UsageError& e) {
    std::cerr << "tiltwing " << cmd.name << ": " << e.what() << "\nusage: " << cmd.usage << "\n";
    return kExitBadInput;
  } catch (const ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ModelError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PlanFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PathError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PlannerInputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitOutputFailed;
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitPluginFailed;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternal;
  } catch (const Cancelled& c) {
    // a stop is not a failure: the files written so far are complete, the temporaries are gone
    std::cerr << "tiltwing " << cmd.name << ": interrupted" << bySignal(cancelSignal()) << " during " << c.where()
              << "; complete files kept, no partial file left\n";
    return kExitInterrupted;
  }
}

}  // namespace tiltwing
