#include "tsim/sweep/sweep_metrics.hpp"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tsim/dynamics/torque_error.hpp"
#include "tsim/formats/experiment.hpp"
#include "tsim/runner/experiment_runner.hpp"
#include "tsim/runner/library_torques.hpp"
#include "tsim/runner/report_cells.hpp"
#include "tsim/runner/run_report.hpp"
#include "tsim/formats/robot_json.hpp"
#include "tsim/runner/sequential_baseline.hpp"
#include "tsim/runner/steady_state.hpp"

namespace tsim::sweep {

namespace {

using namespace tsim::formats;
using namespace tsim::network;
using namespace tsim::runner;
using namespace tsim::sweep;
using kernel::Picoseconds;

// The report columns of a sweep row, in their order (the torque error follows).
constexpr std::string_view sweep_columns[] = {
    "variant",        "platform",       "processors",        "joints",          "period_s",
    "formula_s",      "paper_formula_s", "ratio",            "formula_joint",   "latency_s",
    "first_sample_s", "feeding",        "buffering",         "first_tau_s",     "samples_to_settle",
    "settle_cycle",   "settled_at_s",   "steady_window_begin", "steady_window_end", "speedup",
    "efficiency",     "t_F_s",          "t_B_s",             "t_F_to_F_s",      "t_F_to_B_s",
    "t_B_to_B_s",     "t_Fnext_to_B_s", "t_host_to_F_s",     "t_B_to_host_s",   "critical_processor",
    "cpu_sharing_s",  "channel_instructions_s", "forwarding_s", "io_s",         "scheduling_s",
    "waiting_s",      "cpu_utilisation", "link_utilisation", "samples",         "simulated_s",
    "events"};


// The torques the host received against the exact torques of the experiment's samples: the
// sequential version in double precision, by the dynamics library.
dynamics::TorqueError torque_error(const std::vector<std::vector<double>>& exact, const std::vector<std::vector<double>>& tau) {
    dynamics::TorqueError error;
    for (std::size_t k = 0; k < tau.size(); ++k) error.add(tau[k], exact[k]);
    return error;
}

// Each variant of the run's experiment simulated, and the sequential version fed the same way
// for the speedup.
SimulatedRun simulate(const SweepRun& run, const Experiment& e, const dynamics::Robot& robot) {
    const HardwareSet hardware = load_hardware(e);
    SimulatedRun out;
    std::vector<Picoseconds> periods;
    for (const auto& v : e.variants) {
        out.variants.push_back(run_variant({.experiment = e, .variant = v, .robot = robot, .hardware = hardware, .samples = e.samples, .feeding = run.feeding}));
        periods.push_back(out.variants.back().period);
    }
    out.baseline = sequential_baseline(e, periods, robot, hardware, e.samples, run.feeding);
    return out;
}

// The run report's row of each variant (run_report_writers.hpp), then the torque error. The
// times come from the run's own simulation or from the shared one of the same system; the
// torques from its own simulation, or else from the dynamics library (shared_simulations.hpp).
std::vector<MetricRow> run_experiment(const SweepRun& run, SharedSimulations* shared, const NotSteadySink& not_steady) {
    const Experiment e = read_experiment(run.experiment, run.file);
    const dynamics::Robot robot = load_robot(e.robot_path);
    const auto own = [&] { return simulate(run, e, robot); };
    const SharedSimulations::Result result =
        shared ? shared->get(run.index, own) : SharedSimulations::Result{std::make_shared<SimulatedRun>(own()), true};
    std::vector<VariantRun> runs = result.run->variants;
    if (not_steady)
        for (const auto& r : runs)
            if (!steady(r)) not_steady(run, r, false);
    if (const auto& b = result.run->baseline.simulated; not_steady && b && !steady(*b)) not_steady(run, *b, true);
    if (!result.simulated)
        for (auto& r : runs) r.tau = library_torques(e, robot, r.variant, e.samples);
    RunReport report{run_report_header(e, robot.joints(), e.samples), {}};
    for (const auto& r : runs) {
        const MeasuredRun measured[] = {{&r, speedup(result.run->baseline.period, r.period)}};
        report.variants.push_back(variant_report(measured));
    }
    Experiment exact = e;
    exact.precision = Precision::double_;
    const auto exact_tau = library_torques(exact, robot, Variant::sequential, e.samples);
    std::vector<MetricRow> rows;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const VariantReport& v = report.variants[k];
        MetricRow row = sweep_row(report, v, v.runs.front());
        const dynamics::TorqueError error = torque_error(exact_tau, runs[k].tau);
        row.insert(row.end(), {
                                  {"tau_error_max_Nm", format_number(error.max_abs())},
                                  {"tau_error_rms_Nm", format_number(error.rms_abs())},
                                  {"tau_error_max_rel", format_number(error.max_rel())},
                                  {"tau_error_rms_rel", format_number(error.rms_rel())},
                              });
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace

MetricRow sweep_row(const RunReport& report, const VariantReport& variant, const RunRow& run) {
    const std::uint64_t joint = field_as<std::uint64_t>(run.fields, "formula_joint");
    MetricRow row;
    for (const auto c : sweep_columns) {
        const ReportValue& v = report_value(report, variant, run, c);
        if (const auto* times = std::get_if<JointTimes>(&v)) {
            const bool defined = joint > 0 && joint <= times->size() && (*times)[joint - 1];
            row.push_back({std::string(c), defined ? csv_cell(*(*times)[joint - 1]) : std::string()});
        } else if (const auto* uses = std::get_if<std::vector<UnitUse>>(&v)) {
            double max = 0, sum = 0;
            for (const auto& u : *uses) {
                max = std::max(max, u.utilisation);
                sum += u.utilisation;
            }
            const double mean = uses->empty() ? 0 : sum / static_cast<double>(uses->size());
            row.push_back({fmt::format("{}_max", c), uses->empty() ? "" : format_number(max)});
            row.push_back({fmt::format("{}_mean", c), uses->empty() ? "" : format_number(mean)});
        } else {
            row.push_back({std::string(c), csv_cell(v)});
        }
    }
    return row;
}

RunFunction experiment_run_function(std::shared_ptr<SharedSimulations> shared, NotSteadySink not_steady) {
    return [shared = std::move(shared), not_steady = std::move(not_steady)](const SweepRun& run) {
        return run_experiment(run, shared.get(), not_steady);
    };
}

}  // namespace tsim::sweep
