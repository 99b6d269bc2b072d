#include "tsim/explore/design_space.hpp"

#include <mutex>
#include <optional>

#include "tsim/explore/candidate_variant.hpp"
#include "tsim/network/crossbar_assignment.hpp"
#include "tsim/runner/experiment_runner.hpp"
#include "tsim/runner/steady_state.hpp"
#include "tsim/sweep/parallel_map.hpp"

namespace tsim::explore {

std::vector<std::optional<runner::VariantRun>> evaluate_variants(const EvaluationSetting& s, std::size_t count,
                                                        const std::function<formats::VariantSpec(std::size_t)>& variant_at) {
    std::vector<std::optional<runner::VariantRun>> results(count);
    std::mutex mutex;  // guards the done_one calls
    const bool auto_crossbars = s.base.platform.crossbars_auto;
    // Of several failures the first variant's is rethrown, whatever thread met it first (the
    // message and exit code do not depend on --jobs).
    sweep::parallel_map(
        count, s.jobs,
        [&](std::size_t k) {
            std::optional<runner::VariantRun> result;
            const formats::VariantSpec v = variant_at(k);
            try {
                runner::VariantRun r = runner::run_variant(
                    {.experiment = s.experiment, .variant = v, .robot = s.robot, .hardware = s.hardware, .samples = s.samples, .feeding = s.feeding});
                // Made here for the variant (run_variant lists only those it makes itself).
                if (auto_crossbars) r.c004_connections = network::crossbar_connection_names(v.platform);
                result = std::move(r);
            } catch (const runner::SimulatedDeadlock&) {
            }
            if (s.done_one) {
                const std::lock_guard lock(mutex);
                s.done_one();
            }
            return result;
        },
        [&](std::size_t k, std::optional<runner::VariantRun>&& r) { results[k] = std::move(r); });
    return results;
}

std::vector<Evaluated> evaluate(const EvaluationSetting& s, const std::vector<Candidate>& space) {
    const std::size_t joints = s.robot.joints();
    auto runs = evaluate_variants(s, space.size(), [&](std::size_t k) { return candidate_variant(s.base, space[k], joints, s.experiment.algorithm); });
    std::vector<Evaluated> out;
    for (std::size_t k = 0; k < space.size(); ++k) out.push_back(Evaluated{space[k], std::move(runs[k])});
    return out;
}

kernel::Picoseconds objective_of(const runner::VariantRun& run, Objective objective) {
    return objective == Objective::period ? run.period : run.latency;
}

std::vector<std::size_t> pareto_front(const std::vector<Evaluated>& evaluated, Objective objective) {
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < evaluated.size(); ++k)
        if (evaluated[k].run && runner::steady(*evaluated[k].run)) order.push_back(k);
    // By processors, then objective, then candidate order: a point is on the front when its
    // objective is smaller than that of every point before it.
    const auto value = [&](std::size_t k) { return objective_of(*evaluated[k].run, objective); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const runner::VariantRun& ra = *evaluated[a].run;
        const runner::VariantRun& rb = *evaluated[b].run;
        return ra.processors != rb.processors ? ra.processors < rb.processors : value(a) < value(b);
    });
    std::vector<std::size_t> front;
    for (const std::size_t k : order)
        if (front.empty() || value(k) < value(front.back())) front.push_back(k);
    return front;
}

}  // namespace tsim::explore
