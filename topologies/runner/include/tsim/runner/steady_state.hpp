#pragma once
// Whether a run reached its steady state in the samples simulated, judged by its own lower bound
// (period_bound.hpp): every steady state's period is at least the bound, so a period below it is
// not that of the placement. It comes from a steady window that caught the pipelines filling (while
// the queues form each sample's latency grows, so the intervals are short), part of a cycle of
// unequal intervals (a window of a cycle-2 pipeline that holds one more short interval than long
// ones), or the drain: a run too short for the settled window falls back to the fixed one
// (steady_window.hpp), which nothing checks for repetition. More samples settle it.
#include <string>

#include "tsim/runner/variant_run.hpp"

namespace tsim::runner {

bool steady(const VariantRun& run) noexcept;

// The warning `tsim run` and `tsim sweep` print for a run that is not steady (after their
// "tsim CMD: warning: " and any context), without a newline: the variant and feeding, its period
// against its bound in microseconds, the samples and the steady window. `baseline`: the run is the
// hidden sequential run a speedup is measured against (sequential_baseline.hpp), and says so.
std::string not_steady_message(const VariantRun& run, bool baseline = false);

}  // namespace tsim::runner
