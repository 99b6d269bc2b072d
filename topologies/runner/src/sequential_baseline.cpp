#include "tsim/runner/sequential_baseline.hpp"

#include "tsim/runner/experiment_runner.hpp"

namespace tsim::runner {

SequentialBaseline sequential_baseline(const formats::Experiment& experiment, std::span<const kernel::Picoseconds> periods,
                                     const dynamics::Robot& robot, const network::HardwareSet& hardware, std::size_t samples,
                                     formats::Feeding feeding) {
    for (std::size_t k = 0; k < experiment.variants.size() && k < periods.size(); ++k)
        if (experiment.variants[k].variant == formats::Variant::sequential) return {periods[k], std::nullopt};
    formats::VariantSpec baseline = experiment.variants.front();
    baseline.variant = formats::Variant::sequential;
    baseline.mapping = formats::MappingSpec{baseline.mapping.where, formats::Variant::sequential, false, {}};
    VariantRun run =
        run_variant({.experiment = experiment, .variant = baseline, .robot = robot, .hardware = hardware, .samples = samples, .feeding = feeding});
    run.tau.clear();
    const kernel::Picoseconds period = run.period;
    return {period, std::move(run)};
}

double speedup(kernel::Picoseconds baseline, kernel::Picoseconds period) {
    return static_cast<double>(baseline.count()) / static_cast<double>(period.count());
}

}  // namespace tsim::runner
