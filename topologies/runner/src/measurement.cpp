#include "measurement.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "breakdown.hpp"
#include "formula.hpp"
#include "utilisation.hpp"

namespace tsim::runner {

using kernel::Picoseconds;

Measurement::Measurement(const kernel::Kernel& kernel, t805::Network& network, std::size_t joints, std::size_t samples,
                         std::size_t first, std::size_t last)
    : kernel_(kernel),
      network_(network),
      joints_(joints),
      samples_(samples),
      first_(first),
      window_(samples, first, last),
      fastest_compute_(2 * joints),
      sample_start_(samples, Picoseconds{-1}),
      sample_done_(samples, Picoseconds::zero()),
      taus_in_(samples, 0),
      tau_(samples, std::vector<double>(joints, 0.0)) {}

std::uint32_t Measurement::add_channel(const formats::TaskMessage& message, TransferTiming timing) {
    channels_.emplace_back(message, timing);
    return static_cast<std::uint32_t>(channels_.size() - 1);
}

// A task's compute time: the CPU time its compute takes (the cost at the cycle table), the
// fastest steady-window instance; any preemption shows as elapsed time beyond it.
void Measurement::computed(std::size_t task, std::size_t t, Picoseconds cpu) {
    if (!measured(t)) return;
    auto& best = fastest_compute_[task];
    if (!best || cpu < *best) best = cpu;
}

void Measurement::sample_started(std::size_t t) {
    if (sample_start_[t] >= Picoseconds::zero()) return;
    sample_start_[t] = kernel_.now();  // the first q of sample t
    window_.sample_started(t);
}

// Samples complete in order: each joint's taus come in order.
void Measurement::tau_taken(std::size_t joint, std::size_t t, double tau) {
    sample_done_[t] = std::max(sample_done_[t], kernel_.now());  // the last tau of sample t
    tau_[t][joint] = tau;
    if (++taus_in_[t] == joints_) window_.completed(t, SampleTimes{sample_start_, sample_done_}, [this] { return all_accounts(); });
}

AllAccounts Measurement::all_accounts() const {
    AllAccounts out;
    for (std::size_t n = 0; n < network_.transputer_count(); ++n) out.push_back(network_.transputer(n).accounts());
    return out;
}

std::optional<Picoseconds> Measurement::transfer_time(formats::MessageKind kind, formats::TaskId from, formats::TaskId to) const {
    for (const auto& m : channels_)
        if (m.message().kind == kind && m.message().from == from && m.message().to == to) return m.fastest();
    throw std::logic_error("experiment runner: no channel " + formats::task_name(from) + "->" + formats::task_name(to));
}

ComponentTimes Measurement::components() const {
    ComponentTimes ct;
    const formats::TaskId host_in{formats::TaskKind::host_input, 0}, host_out{formats::TaskKind::host_output, 0};
    // An algorithm whose B_i needs nothing from F_{i+1} (Newton-Euler) has no such channels.
    const bool frames = std::any_of(channels_.begin(), channels_.end(), [](const auto& m) {
        return m.message().kind == formats::MessageKind::next_forward_to_backward;
    });
    for (std::size_t i = 1; i <= joints_; ++i) {
        const formats::TaskId f{formats::TaskKind::forward, i}, b{formats::TaskKind::backward, i};
        ct.forward.push_back(*fastest_compute_[formats::task_index(f, joints_)]);
        ct.backward.push_back(*fastest_compute_[formats::task_index(b, joints_)]);
        const bool last = i == joints_;
        const formats::TaskId next_f{formats::TaskKind::forward, i + 1}, next_b{formats::TaskKind::backward, i + 1};
        ct.forward_to_forward.push_back(last ? std::nullopt : transfer_time(formats::MessageKind::forward_to_forward, f, next_f));
        ct.forward_to_backward.push_back(transfer_time(formats::MessageKind::forward_to_backward, f, b));
        ct.backward_to_backward.push_back(last ? std::nullopt : transfer_time(formats::MessageKind::backward_to_backward, next_b, b));
        ct.next_forward_to_backward.push_back(last || !frames ? std::nullopt
                                                              : transfer_time(formats::MessageKind::next_forward_to_backward, next_f, b));
        ct.host_to_forward.push_back(transfer_time(formats::MessageKind::host_to_forward, host_in, f));
        ct.backward_to_host.push_back(transfer_time(formats::MessageKind::backward_to_host, b, host_out));
    }
    return ct;
}

VariantRun Measurement::report(const RunSetup& setup, const kernel::RunResult& result) {
    VariantRun r;
    r.variant = setup.variant.variant;
    r.platform = setup.variant.platform.name;
    r.samples = samples_;
    const Window& window = window_.chosen();
    r.end_time = result.end_time;
    r.events = result.events;
    const std::set<std::size_t> used(setup.placement.node_of_task.begin(), setup.placement.node_of_task.begin() + 2 * joints_);
    r.processors = used.size();
    r.window_begin = window.begin;
    r.window_end = window.end;
    const auto window_samples = static_cast<std::int64_t>(window.end - window.begin);
    const Picoseconds duration = sample_done_[window.end - 1] - sample_done_[window.begin - 1];
    r.period = duration / window_samples;
    Picoseconds latency_sum;
    for (std::size_t t = window.begin; t < window.end; ++t) latency_sum += sample_done_[t] - sample_start_[t];
    r.latency = latency_sum / window_samples;
    r.first_sample = sample_done_[0] - sample_start_[0];
    r.feeding = setup.feeding;
    r.buffering = setup.variant.mapping.buffering;
    r.startup = startup_of(SampleTimes{sample_start_, sample_done_}, window.begin, window.end, r.period);
    r.tau = std::move(tau_);
    r.components = components();
    const FormulaValue f = formula_of(r.variant, r.buffering, r.components);
    r.formula = f.formula;
    r.paper_formula = f.paper_formula;
    r.formula_joint = f.joint;
    // The difference, on the processor of the formula's slowest task, per steady sample.
    const std::size_t critical = setup.placement.node_of_task[f.tasks.front()];
    BreakdownInput in{.processor = setup.variant.platform.node_name(critical),
                      .use = window.use(critical),
                      .samples = window_samples,
                      .difference = r.period - r.formula};
    for (std::size_t t = 0; t < 2 * joints_; ++t) {
        if (setup.placement.node_of_task[t] != critical) continue;
        const bool counted = std::find(f.tasks.begin(), f.tasks.end(), t) != f.tasks.end();
        (counted ? in.formula_task_accounts : in.other_task_accounts).push_back(setup.task_account[t]);
    }
    r.breakdown = breakdown_of(in);
    r.cpus = cpu_utilisations(network_, window, duration, used);
    r.links = link_utilisations(network_, setup.variant.platform, r.end_time);
    return r;
}

}  // namespace tsim::runner
