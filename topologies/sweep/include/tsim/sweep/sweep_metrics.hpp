#pragma once
// The run function `tsim sweep` hands the sweep engine: a run's experiment is read, each of its
// variants simulated with the experiment runner (tsim/runner/experiment_runner.hpp), fed by the host
// as in the paper, and each variant's report flattened into one row of named cells, units in the
// names (topologies/sweep/README.md): the run report's figures (period, formula, ratio, latency, start-up,
// speedup, efficiency, the steady window, the breakdown, the component times at the formula's
// joint, CPU and link utilisation), and the error of the
// torques the host received against the exact sequential torques of the dynamics library.
#include <functional>
#include <memory>

#include "tsim/sweep/shared_simulations.hpp"
#include "tsim/runner/run_report.hpp"
#include "tsim/runner/variant_run.hpp"
#include "tsim/sweep/sweep_engine.hpp"
#include "tsim/sweep/sweep_table.hpp"

namespace tsim::sweep {

// Told of each variant of a run whose period is below its lower bound (not steady,
// tsim/runner/steady_state.hpp), and of the run's hidden sequential baseline (`baseline` true);
// called from the threads the runs run on.
using NotSteadySink = std::function<void(const SweepRun& run, const runner::VariantRun& variant, bool baseline)>;

// With `shared`, runs that simulate the same system share one simulation (shared_simulations.hpp);
// with nullptr every run is simulated. `not_steady` (if set) hears of the runs that are not steady.
RunFunction experiment_run_function(std::shared_ptr<SharedSimulations> shared, NotSteadySink not_steady = {});

// The cells of one run of a sweep (before its torque error): the report's figures with the per-joint
// times at the formula's joint and the utilisations as their maximum and mean over the units.
MetricRow sweep_row(const runner::RunReport& report, const runner::VariantReport& variant, const runner::RunRow& run);

}  // namespace tsim::sweep
