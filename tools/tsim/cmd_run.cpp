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
#include "gantt_svg.hpp"
#include "output_file.hpp"
#include "tsim/kernel/chrome_trace.hpp"
#include "tsim/formats/config_files.hpp"
#include "tsim/formats/experiment.hpp"
#include "tsim/runner/experiment_runner.hpp"
#include "tsim/formats/robot_json.hpp"
#include "tsim/runner/sequential_baseline.hpp"
#include "tsim/sweep/sweep_table.hpp"

namespace tsim::tools {

namespace {

using namespace tsim::topologies;
using sim::Picoseconds;

struct RunOptions {
    std::string experiment;
    std::optional<std::size_t> samples;
    std::vector<std::string> settings;
    std::string format = "table";
    std::string csv, trace, gantt;
};

struct Measured {
    VariantRun run;
    std::optional<double> speedup;
};

// Every variant is run twice: as the paper feeds it (host_fed) and free running.
struct Outcome {
    Measured host_fed, free_running;
};

double seconds(Picoseconds p) { return p.seconds(); }
std::string us(Picoseconds p) { return fmt::format("{:.2f}", static_cast<double>(p.count()) / 1e6); }
std::string us(const std::optional<Picoseconds>& p) { return p ? us(*p) : std::string("-"); }
// The variant's name, with " double" when its mapping is double-buffered.
std::string label(const VariantRun& r) {
    return std::string(to_string(r.variant)) + (r.buffering == Buffering::double_ ? " double" : "");
}
// The same as a file name part.
std::string file_label(const VariantRun& r) {
    return std::string(to_string(r.variant)) + (r.buffering == Buffering::double_ ? "-double" : "");
}
double ratio(const VariantRun& r) { return static_cast<double>(r.period.count()) / static_cast<double>(r.formula.count()); }

// FILE for one variant, FILE with ".VARIANT" before its extension when there are several.
std::string output_path(const std::string& path, const VariantRun& r, std::size_t variants) {
    if (variants == 1) return path;
    const std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + "." + file_label(r) + p.extension().string())).string();
}

// The JSON report, built with nlohmann::json (its names escaped, its numbers printed with the
// fewest digits that read back to the same double) and keyed with the vocabulary of
// tools/README.md, "Output fields": the sweep table's column names.
using Json = nlohmann::ordered_json;

Json time_json(const std::optional<Picoseconds>& p) { return p ? Json(p->seconds()) : Json(nullptr); }
template <class T>
Json optional_json(const std::optional<T>& v) { return v ? Json(*v) : Json(nullptr); }

template <class Times>
Json times_json(const Times& v) {
    Json out = Json::array();
    for (const auto& t : v) out.push_back(time_json(t));
    return out;
}

Json use_json(const std::vector<UnitUse>& uses) {
    Json out = Json::object();
    for (const auto& u : uses) out[u.name] = u.utilisation;
    return out;
}

Json components_json(const ComponentTimes& c) {
    return {{"t_F_s", times_json(c.forward)},
            {"t_B_s", times_json(c.backward)},
            {"t_F_to_F_s", times_json(c.forward_to_forward)},
            {"t_F_to_B_s", times_json(c.forward_to_backward)},
            {"t_B_to_B_s", times_json(c.backward_to_backward)},
            {"t_Fnext_to_B_s", times_json(c.next_forward_to_backward)},
            {"t_host_to_F_s", times_json(c.host_to_forward)},
            {"t_B_to_host_s", times_json(c.backward_to_host)}};
}

Json breakdown_json(const Breakdown& b) {
    return {{"critical_processor", b.processor},
            {"cpu_sharing_s", seconds(b.cpu_sharing)},
            {"channel_instructions_s", seconds(b.channel_instructions)},
            {"forwarding_s", seconds(b.forwarding)},
            {"io_s", seconds(b.io)},
            {"scheduling_s", seconds(b.scheduling)},
            {"waiting_s", seconds(b.waiting)}};
}

// The keys one simulated run reports, host fed or free running, added to `out`.
void add_run_json(Json& out, const Measured& m) {
    const VariantRun& r = m.run;
    out["feeding"] = to_string(r.feeding);
    out["period_s"] = seconds(r.period);
    out["bound_s"] = seconds(r.bound);
    out["formula_s"] = seconds(r.formula);
    out["paper_formula_s"] = seconds(r.paper_formula);
    out["ratio"] = ratio(r);
    out["formula_joint"] = r.formula_joint;
    out["latency_s"] = seconds(r.latency);
    out["first_sample_s"] = seconds(r.first_sample);
    out["startup"] = {{"first_tau_s", seconds(r.startup.first_tau)},
                      {"samples_to_settle", optional_json(r.startup.samples_to_settle)},
                      {"settle_cycle", optional_json(r.startup.cycle)},
                      {"settled_at_s", time_json(r.startup.settled_at)}};
    out["speedup"] = m.speedup ? Json(*m.speedup) : Json(nullptr);
    out["efficiency"] = m.speedup ? Json(*m.speedup / static_cast<double>(r.processors)) : Json(nullptr);
    out["steady_window_begin"] = r.window_begin;
    out["steady_window_end"] = r.window_end;
    out["simulated_s"] = seconds(r.end_time);
    out["events"] = r.events;
    out["components"] = components_json(r.components);
    out["breakdown"] = breakdown_json(r.breakdown);
    out["cpu_utilisation"] = use_json(r.cpus);
    out["link_utilisation"] = use_json(r.links);
    out["tau"] = r.tau.back();
}

std::string report_json(const Experiment& e, const std::vector<Outcome>& outcomes) {
    const VariantRun& first = outcomes.front().host_fed.run;
    Json out = {{"experiment", e.name},
                {"robot", e.robot_path},
                {"joints", first.tau.front().size()},
                {"samples", first.samples},
                {"dt_s", e.dt_s},
                {"precision", to_string(e.precision)},
                {"predictor", dynamics::name_of(e.predictor)},
                {"variants", Json::array()}};
    for (const auto& outcome : outcomes) {
        const VariantRun& r = outcome.host_fed.run;
        Json v = {{"variant", to_string(r.variant)},
                  {"buffering", to_string(r.buffering)},
                  {"platform", r.platform},
                  {"c004_connections", r.c004_connections},
                  {"processors", r.processors}};
        add_run_json(v, outcome.host_fed);
        v["host_io_s"] = seconds(r.period - outcome.free_running.run.period);
        Json free_running = Json::object();
        add_run_json(free_running, outcome.free_running);
        v["free_running"] = std::move(free_running);
        out["variants"].push_back(std::move(v));
    }
    return out.dump() + "\n";
}

std::string formula_text(Variant v, Buffering b) {
    switch (v) {
        case Variant::sequential: return "sum over i of t(F_i)+t(B_i)";
        case Variant::prediction: return b == Buffering::double_ ? "max(t(F_i), t(F_i->F_i+1))" : "t(F_i)+t(F_i->F_i+1)";
        case Variant::modified:
        case Variant::wavefront: return "t(F_i)+t(B_i)";
    }
    return "";
}

// "K/C": K samples before the intervals repeat with a cycle of C samples.
std::string startup_text(const Startup& s) {
    return s.samples_to_settle ? fmt::format("{}/{}", *s.samples_to_settle, *s.cycle) : std::string("-");
}

std::string summary_rows(const std::vector<Outcome>& outcomes, Measured Outcome::*feeding) {
    std::string out = fmt::format("{:<17} {:>5} {:>10} {:>10} {:>6} {:>10} {:>10} {:>7} {:>10} {:>8} {:>6}  {}\n", "variant",
                                  "procs", "period", "formula", "ratio", "latency", "1st tau", "settle", "settled at",
                                  "speedup", "effic.", "platform");
    for (const auto& outcome : outcomes) {
        const Measured& o = outcome.*feeding;
        const VariantRun& r = o.run;
        out += fmt::format("{:<17} {:>5} {:>10} {:>10} {:>6.3f} {:>10} {:>10} {:>7} {:>10} {:>8} {:>6}  {}\n", label(r),
                           r.processors, us(r.period), us(r.formula), ratio(r), us(r.latency), us(r.startup.first_tau),
                           startup_text(r.startup), us(r.startup.settled_at),
                           o.speedup ? fmt::format("{:.2f}", *o.speedup) : "-",
                           o.speedup ? fmt::format("{:.2f}", *o.speedup / static_cast<double>(r.processors)) : "-",
                           r.platform);
    }
    return out;
}

std::string details(const Measured& o) {
    const VariantRun& r = o.run;
    const ComponentTimes& c = r.components;
    const Breakdown& b = r.breakdown;
    std::string out = fmt::format("\n{}, {} (steady window: samples [{}, {}); formula {} at i = {})\n", label(r),
                                  to_string(r.feeding), r.window_begin, r.window_end, formula_text(r.variant, r.buffering),
                                  r.formula_joint);
    out += fmt::format("  {:>3} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "i", "t(F_i)", "t(B_i)", "F->F+1", "F->B",
                       "B+1->B", "F+1->B", r.feeding == Feeding::host_fed ? "host->F" : "src->F",
                       r.feeding == Feeding::host_fed ? "B->host" : "B->sink");
    for (std::size_t i = 0; i < c.forward.size(); ++i)
        out += fmt::format("  {:>3} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}\n", i + 1, us(c.forward[i]),
                           us(c.backward[i]), us(c.forward_to_forward[i]), us(c.forward_to_backward[i]),
                           us(c.backward_to_backward[i]), us(c.next_forward_to_backward[i]), us(c.host_to_forward[i]),
                           us(c.backward_to_host[i]));
    out += fmt::format("  period {} against a lower bound of {} for this placement and buffering\n", us(r.period), us(r.bound));
    out += fmt::format("  period - formula = {} on {}: CPU sharing {} + channel instructions {} + forwarding {} + "
                       "I/O {} + scheduling {} + waiting {}\n",
                       us(r.period - r.formula), b.processor, us(b.cpu_sharing), us(b.channel_instructions),
                       us(b.forwarding), us(b.io), us(b.scheduling), us(b.waiting));
    out += "  CPU utilisation:";
    for (const auto& u : r.cpus) out += fmt::format(" {} {:.0f}%", u.name, 100 * u.utilisation);
    out += "\n  link utilisation:";
    for (const auto& u : r.links) out += fmt::format(" {} {:.0f}%", u.name, 100 * u.utilisation);
    out += "\n  tau (last sample):";
    for (const double t : r.tau.back()) out += fmt::format(" {:.6g}", t);
    return out + "\n";
}

std::string report_table(const Experiment& e, const std::vector<Outcome>& outcomes) {
    const VariantRun& first = outcomes.front().host_fed.run;
    std::string out = fmt::format("{}: {} joints, {} samples, dt {} s, {} precision, {} predictor (times in microseconds)\n",
                                  e.name, first.tau.front().size(), first.samples, e.dt_s, to_string(e.precision),
                                  dynamics::name_of(e.predictor));
    out += "\nhost fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)\n";
    out += summary_rows(outcomes, &Outcome::host_fed);
    out += "\nfree running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)\n";
    out += summary_rows(outcomes, &Outcome::free_running);
    out += "\nhost I/O (host-fed period - free-running period):";
    for (const auto& o : outcomes)
        out += fmt::format(" {} {}", label(o.host_fed.run), us(o.host_fed.run.period - o.free_running.run.period));
    out += "\n";
    for (const auto& o : outcomes)
        if (!o.host_fed.run.c004_connections.empty()) {
            out += fmt::format("C004 connections made for {}:", label(o.host_fed.run));
            for (const auto& c : o.host_fed.run.c004_connections) out += " " + c;
            out += "\n";
        }
    for (const auto& o : outcomes) out += details(o.host_fed) + details(o.free_running);
    return out;
}

// The CSV: the JSON's names (the sweep table's columns), numbers in the same shortest form.
std::string report_csv(const std::vector<Outcome>& outcomes) {
    const auto number = [](double v) { return format_number(v); };
    std::string out = "variant,platform,processors,period_s,formula_s,ratio,latency_s,first_sample_s,speedup,efficiency,"
                      "feeding,samples_to_settle,settled_at_s,buffering\n";
    for (const auto& outcome : outcomes)
        for (const Measured* o : {&outcome.host_fed, &outcome.free_running}) {
            const VariantRun& r = o->run;
            out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(to_string(r.variant)),
                               csv_field(r.platform), r.processors, number(seconds(r.period)), number(seconds(r.formula)),
                               number(ratio(r)), number(seconds(r.latency)), number(seconds(r.first_sample)),
                               o->speedup ? number(*o->speedup) : "",
                               o->speedup ? number(*o->speedup / static_cast<double>(r.processors)) : "", to_string(r.feeding),
                               r.startup.samples_to_settle ? std::to_string(*r.startup.samples_to_settle) : "",
                               r.startup.settled_at ? number(r.startup.settled_at->seconds()) : "", to_string(r.buffering));
        }
    return out;
}

// A deadlock (SimulatedDeadlock) leaves through main, which reports it with exit code 3.
int run(const RunOptions& o) {
    // On disk, or else among the built-in configs (topologies/README.md, "Built-in configs").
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

    // Open every output first: a bad path is reported before minutes of simulation.
    std::optional<OutputFile> csv;
    if (!o.csv.empty()) csv.emplace(o.csv);

    std::vector<Outcome> outcomes;
    std::vector<Picoseconds> host_fed, free_running;
    // The interval recorder runs only for the trace and Gantt chart (of the host-fed run).
    const bool record = !o.trace.empty() || !o.gantt.empty();
    for (const auto& v : e.variants) {
        outcomes.push_back({{run_variant(e, v, robot, hardware, samples, Feeding::host_fed, record), std::nullopt},
                            {run_variant(e, v, robot, hardware, samples, Feeding::free_running), std::nullopt}});
        host_fed.push_back(outcomes.back().host_fed.run.period);
        free_running.push_back(outcomes.back().free_running.run.period);
    }
    // Speedup against the sequential version fed the same way.
    const Picoseconds host_fed_baseline = sequential_baseline(e, host_fed, robot, hardware, samples, Feeding::host_fed);
    const Picoseconds free_baseline = sequential_baseline(e, free_running, robot, hardware, samples, Feeding::free_running);
    for (auto& oc : outcomes) {
        oc.host_fed.speedup = speedup(host_fed_baseline, oc.host_fed.run.period);
        oc.free_running.speedup = speedup(free_baseline, oc.free_running.run.period);
    }

    std::vector<std::unique_ptr<OutputFile>> files;
    // The trace and Gantt chart are those of the host-fed run.
    for (const auto& outcome : outcomes) {
        const Measured& oc = outcome.host_fed;
        if (!o.trace.empty()) {
            files.push_back(std::make_unique<OutputFile>(output_path(o.trace, oc.run, outcomes.size())));
            sim::write_chrome_trace(oc.run.recording, files.back()->stream());
        }
        if (!o.gantt.empty()) {
            files.push_back(std::make_unique<OutputFile>(output_path(o.gantt, oc.run, outcomes.size())));
            files.back()->stream() << gantt_svg(oc.run.recording, fmt::format("{}: {} on {}", e.name, label(oc.run), oc.run.platform));
        }
    }
    if (csv) csv->stream() << report_csv(outcomes);
    const std::string text = o.format == "json" ? report_json(e, outcomes) : report_table(e, outcomes);
    if (csv) csv->commit();
    for (auto& f : files) f->commit();
    std::fputs(text.c_str(), stdout);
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
    cmd->add_option("--samples", o->samples, "number of samples to simulate (default: the experiment's)");
    cmd->add_option("--set", o->settings, "KEY=VALUE: change the experiment before it is read (repeatable), e.g.\n"
                                          "samples=50, link_speed_mbit_s=10, overrides.cpu.clock_mhz.value=25");
    cmd->add_option("--format", o->format, "output format")->check(CLI::IsMember({"table", "json"}));
    cmd->add_option("--csv", o->csv, "also write one CSV row per variant to FILE");
    cmd->add_option("--trace", o->trace, "write the Chrome trace of each variant (FILE, or FILE.VARIANT with several)");
    cmd->add_option("--gantt", o->gantt, "write an SVG Gantt chart per processor and link of each variant");
    cmd->callback([&runner, o] { runner = [o] { return run(*o); }; });
}

}  // namespace tsim::tools
