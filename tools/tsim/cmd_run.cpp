// tsim run EXPERIMENT: simulates every variant of an experiment on its platform and reports the
// steady-state period, latency, the paper's formula evaluated with the simulated component times,
// the ratio and its breakdown, speedup and efficiency against the sequential version on one T805,
// and CPU and link utilisations.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "tsim/kernel/gantt_svg.hpp"
#include "output_file.hpp"
#include "tsim/runner/run_report_writers.hpp"
#include "time_option.hpp"
#include "tsim/kernel/chrome_trace.hpp"
#include "tsim/formats/config_files.hpp"
#include "tsim/formats/experiment.hpp"
#include "tsim/runner/experiment_runner.hpp"
#include "tsim/formats/robot_json.hpp"
#include "tsim/runner/run_report.hpp"
#include "tsim/runner/sequential_baseline.hpp"
#include "tsim/runner/steady_state.hpp"

namespace tsim::tools {

namespace {

using namespace tsim::formats;
using namespace tsim::network;
using namespace tsim::runner;
using kernel::Picoseconds;
using kernel::gantt_svg;

struct RunOptions {
    std::string experiment;
    std::optional<std::size_t> samples;
    std::vector<std::string> settings;
    std::string format = "table";
    std::string csv, trace, gantt;
    std::string from, to;  // the trace window, as simulated times with their units
};

// The part of simulated time the trace and Gantt chart keep (--from, --to), checked before anything runs.
kernel::TimeWindow trace_window(const RunOptions& o) {
    kernel::TimeWindow window;
    if (o.from.empty() && o.to.empty()) return window;
    if (o.trace.empty() && o.gantt.empty())
        throw InputError(o.from.empty() ? "--to" : "--from", "", "a trace window needs --trace or --gantt");
    if (!o.from.empty()) window.from = parse_simulated_time(o.from, "--from");
    if (!o.to.empty()) window.to = parse_simulated_time(o.to, "--to");
    if (window.to <= window.from)
        throw InputError("--to", "", fmt::format("the window ends ({}) before it begins (--from {})", o.to,
                                                 o.from.empty() ? "0s" : o.from));
    return window;
}

// FILE for one variant, FILE with ".VARIANT" before its extension when there are several.
std::string output_path(const std::string& path, const VariantRun& r, std::size_t variants) {
    if (variants == 1) return path;
    const std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + "." + variant_label(r.variant, r.buffering, "-") + p.extension().string())).string();
}

// A deadlock (SimulatedDeadlock) leaves through main, which reports it with exit code 3.
int run(const RunOptions& o) {
    // On disk, or else among the built-in configs (topologies/formats/README.md, "Built-in configs").
    const std::string file = locate("", o.experiment);
    nlohmann::json document = load_json_file(file);
    for (const auto& s : o.settings) {
        const auto eq = s.find('=');
        if (eq == std::string::npos) throw InputError("--set", s, "expected KEY=VALUE");
        apply_setting(document, std::string_view(s).substr(0, eq), std::string_view(s).substr(eq + 1));
    }
    const Experiment e = read_experiment(document, file);
    const dynamics::Robot robot = load_robot(e.robot_path);
    const HardwareSet hardware = load_hardware(e);
    const std::size_t samples = o.samples.value_or(e.samples);
    const kernel::TimeWindow window = trace_window(o);

    // Open every output first: a bad path is reported before minutes of simulation.
    std::optional<OutputFile> csv;
    if (!o.csv.empty()) csv.emplace(o.csv);

    // Every variant is run twice: as the paper feeds it (host_fed) and free running. The interval
    // recorder runs only for the trace and Gantt chart (of the host-fed run).
    const bool record = !o.trace.empty() || !o.gantt.empty();
    std::vector<VariantRun> host_fed, free_running;
    std::vector<Picoseconds> host_fed_periods, free_running_periods;
    for (const auto& v : e.variants) {
        host_fed.push_back(run_variant({.experiment = e, .variant = v, .robot = robot, .hardware = hardware, .samples = samples,
                                        .feeding = Feeding::host_fed, .record = record, .window = window}));
        free_running.push_back(run_variant(
            {.experiment = e, .variant = v, .robot = robot, .hardware = hardware, .samples = samples, .feeding = Feeding::free_running}));
        host_fed_periods.push_back(host_fed.back().period);
        free_running_periods.push_back(free_running.back().period);
    }
    // Speedup against the sequential version fed the same way.
    const SequentialBaseline host_fed_baseline = sequential_baseline(e, host_fed_periods, robot, hardware, samples, Feeding::host_fed);
    const SequentialBaseline free_baseline =
        sequential_baseline(e, free_running_periods, robot, hardware, samples, Feeding::free_running);
    RunReport report{run_report_header(e, host_fed.front().tau.front().size(), host_fed.front().samples), {}};
    for (std::size_t k = 0; k < host_fed.size(); ++k) {
        const MeasuredRun runs[] = {{&host_fed[k], speedup(host_fed_baseline.period, host_fed[k].period)},
                                    {&free_running[k], speedup(free_baseline.period, free_running[k].period)}};
        report.variants.push_back(variant_report(runs));
    }

    std::vector<std::unique_ptr<OutputFile>> files;
    // The trace and Gantt chart are those of the host-fed run.
    for (const VariantRun& r : host_fed) {
        if (!o.trace.empty()) {
            files.push_back(std::make_unique<OutputFile>(output_path(o.trace, r, host_fed.size())));
            kernel::write_chrome_trace(r.recording, files.back()->stream());
        }
        if (!o.gantt.empty()) {
            files.push_back(std::make_unique<OutputFile>(output_path(o.gantt, r, host_fed.size())));
            const std::string title = fmt::format("{}: {} on {}", e.name, variant_label(r.variant, r.buffering), r.platform);
            files.back()->stream() << gantt_svg(r.recording, title);
        }
    }
    if (csv) csv->stream() << report_csv(report);
    const std::string text = o.format == "json" ? report_json(report) : report_table(report);
    if (csv) csv->commit();
    for (auto& f : files) f->commit();
    std::fputs(text.c_str(), stdout);
    // A period below its bound is not a steady state's (steady_state.hpp): the report keeps it, but
    // not silently.
    for (std::size_t k = 0; k < host_fed.size(); ++k)
        for (const VariantRun* r : {&host_fed[k], &free_running[k]})
            if (!steady(*r)) std::fprintf(stderr, "tsim run: warning: %s (--samples)\n", not_steady_message(*r).c_str());
    for (const SequentialBaseline* b : {&host_fed_baseline, &free_baseline})
        if (b->simulated && !steady(*b->simulated))
            std::fprintf(stderr, "tsim run: warning: %s (--samples)\n", not_steady_message(*b->simulated, true).c_str());
    return exit_ok;
}

}  // namespace

void register_run(CLI::App& app, CommandRunner& runner) {
    auto* cmd = app.add_subcommand(
        "run",
        "Simulate an experiment's variants on their transputer networks and report period, latency, the paper's\n"
        "formula with the simulated component times, ratio and breakdown, speedup, efficiency and utilisations.\n"
        "Example: tsim run configs/experiments/fast9_puma560.json --samples 30 --set link_speed_mbit_s=10");
    auto o = std::make_shared<RunOptions>();
    cmd->add_option("EXPERIMENT", o->experiment, "experiment file (JSON)")->required();
    cmd->add_option("--samples", o->samples, "number of samples to simulate (default: the experiment's); a run too short\n"
                                             "for its steady state (its period below its lower bound) is warned of on stderr");
    cmd->add_option("--set", o->settings, "KEY=VALUE: change the experiment before it is read (repeatable), e.g.\n"
                                          "samples=50, link_speed_mbit_s=10, overrides.cpu.clock_mhz.value=25,\n"
                                          "implementation=specialised (task code per link; default general: the paper's one routine)");
    cmd->add_option("--format", o->format, "output format")->check(CLI::IsMember({"table", "json"}));
    cmd->add_option("--csv", o->csv, "also write one CSV row per variant to FILE");
    cmd->add_option("--trace", o->trace, "write the Chrome trace of each variant (FILE, or FILE.VARIANT with several)");
    cmd->add_option("--gantt", o->gantt, "write an SVG Gantt chart per processor and link of each variant");
    cmd->add_option("--from", o->from, "trace and Gantt chart: keep only intervals that end after this simulated time,\n"
                                       "a number and its unit (s, ms, us, ns, ps), e.g. 2ms or 150us (default: 0)");
    cmd->add_option("--to", o->to, "trace and Gantt chart: keep only intervals that begin before this simulated time,\n"
                                   "e.g. 2.5ms (default: the end of the run); memory grows with the window, not the run");
    cmd->callback([&runner, o] { runner = [o] { return run(*o); }; });
}

}  // namespace tsim::tools
