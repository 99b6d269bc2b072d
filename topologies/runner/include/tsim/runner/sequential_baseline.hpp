#pragma once
// The baseline of the run report's speedup and efficiency: the steady-state period of the
// sequential version on one T805 (the paper's speedup is against the one-processor programme,
// dynamics/README.md). `tsim run` and `tsim sweep` report against the same baseline.
#include <cstddef>
#include <optional>
#include <span>

#include "tsim/dynamics/robot.hpp"
#include "tsim/kernel/time.hpp"
#include "tsim/formats/experiment.hpp"
#include "tsim/network/platform_network.hpp"
#include "tsim/runner/variant_run.hpp"

namespace tsim::runner {

// The baseline's period, and the run simulated for it when the experiment lists no sequential
// variant (its torques dropped): whether that run reached its steady state is the baseline's
// (steady_state.hpp), and nothing else reports it.
struct SequentialBaseline {
    kernel::Picoseconds period;
    std::optional<VariantRun> simulated;
};

// `periods[k]` is the simulated period of `experiment.variants[k]`. The baseline is the period of
// the experiment's first sequential variant if it has one; otherwise the sequential version is
// simulated for `samples` samples on one T805 of the first variant's platform, fed as `periods` were.
SequentialBaseline sequential_baseline(const formats::Experiment& experiment, std::span<const kernel::Picoseconds> periods,
                                     const dynamics::Robot& robot, const network::HardwareSet& hardware, std::size_t samples,
                                     formats::Feeding feeding = formats::Feeding::host_fed);

// baseline / period: how many times faster than the sequential version a variant runs.
double speedup(kernel::Picoseconds baseline, kernel::Picoseconds period);

}  // namespace tsim::runner
