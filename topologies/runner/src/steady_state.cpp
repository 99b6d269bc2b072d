#include "tsim/runner/steady_state.hpp"

#include <fmt/format.h>

#include "tsim/formats/feeding.hpp"
#include "tsim/runner/run_report.hpp"

namespace tsim::runner {

bool steady(const VariantRun& run) noexcept { return run.period >= run.bound; }

std::string not_steady_message(const VariantRun& run, bool baseline) {
    const auto us = [](kernel::Picoseconds p) { return static_cast<double>(p.count()) / 1e6; };
    return fmt::format("{}{} ({}): period {:.2f} us is below its lower bound {:.2f} us, which every steady state respects: "
                       "{} samples do not reach a steady state (steady window: samples [{}, {})); run more samples",
                       baseline ? "the speedup's baseline, " : "", variant_label(run.variant, run.buffering), formats::to_string(run.feeding), us(run.period), us(run.bound),
                       run.samples, run.window_begin, run.window_end);
}

}  // namespace tsim::runner
