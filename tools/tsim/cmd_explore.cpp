// tsim explore EXPERIMENT: simulates the design space of one variant of an experiment on its
// platform (topologies/explore/include/tsim/explore/design_space.hpp: the generated placement
// folded onto 1 .. the needed processors, single- and double-buffered, the C004s configured for
// each) and prints every candidate and the Pareto front of processors against period. The first
// part of issue 12's explore: the search is exhaustive over that space.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "tsim/explore/design_space.hpp"
#include "tsim/formats/config_files.hpp"
#include "tsim/formats/robot_json.hpp"
#include "tsim/runner/experiment_runner.hpp"

namespace tsim::tools {

namespace {

using namespace tsim::topologies;
using Json = nlohmann::ordered_json;

struct ExploreOptions {
    std::string experiment;
    std::string variant = "prediction";
    std::string feeding = "free_running";
    std::size_t samples = 20;
    unsigned jobs = 1;
    std::string format = "table";
};

std::string us(sim::Picoseconds p) { return fmt::format("{:.2f}", static_cast<double>(p.count()) / 1e6); }
std::string buffering_name(const Candidate& c) { return std::string(to_string(c.buffering)); }

const VariantSpec& chosen_variant(const Experiment& e, const std::string& name) {
    const auto v = parse_variant(name);
    if (!v) throw InputError("--variant", name, "expected sequential, prediction, modified or wavefront");
    for (const auto& spec : e.variants)
        if (spec.variant == *v) return spec;
    throw InputError("--variant", name, fmt::format("experiment {} has no {} variant", e.name, name));
}

Json point_json(const Evaluated& x) {
    return {{"processors", x.run->processors}, {"buffering", buffering_name(x.candidate)},
            {"period_s", x.run->period.seconds()}, {"latency_s", x.run->latency.seconds()},
            {"bound_s", x.run->bound.seconds()}, {"c004_connections", x.run->c004_connections}};
}

std::string report_json(const std::vector<Evaluated>& all, const std::vector<std::size_t>& front) {
    Json out = {{"method", "exhaustive"}, {"evaluated", all.size()}, {"front", Json::array()}};
    for (const std::size_t k : front) out["front"].push_back(point_json(all[k]));
    out["best"] = point_json(all[front.back()]);
    return out.dump() + "\n";
}

std::string report_table(const Experiment& e, const VariantSpec& v, const std::string& feeding,
                         const std::vector<Evaluated>& all, const std::vector<std::size_t>& front) {
    std::string out = fmt::format("{}: {} on {}, {}, {} candidates, exhaustive search (times in microseconds)\n", e.name,
                                  to_string(v.variant), v.platform.name, feeding, all.size());
    out += fmt::format("{:>5} {:<9} {:>10} {:>10} {:>10}  {}\n", "procs", "buffering", "period", "latency", "bound", "front");
    for (std::size_t k = 0; k < all.size(); ++k) {
        const Evaluated& x = all[k];
        const bool on_front = std::find(front.begin(), front.end(), k) != front.end();
        if (!x.run) {
            out += fmt::format("{:>5} {:<9} {:>10}\n", x.candidate.processors, buffering_name(x.candidate), "deadlock");
            continue;
        }
        out += fmt::format("{:>5} {:<9} {:>10} {:>10} {:>10}{}\n", x.run->processors, buffering_name(x.candidate),
                           us(x.run->period), us(x.run->latency), us(x.run->bound), on_front ? "  *" : "");
    }
    return out;
}

int explore(const ExploreOptions& o) {
    const std::string file = locate("", o.experiment);
    const Experiment e = read_experiment(load_json_file(file), file);
    const VariantSpec& v = chosen_variant(e, o.variant);
    const dynamics::Robot robot = load_robot(e.robot_path);
    const HardwareSet hardware = load_hardware(e);
    const Feeding feeding = o.feeding == "host_fed" ? Feeding::host_fed : Feeding::free_running;
    const auto all = evaluate_all(e, v, robot, hardware, o.samples, feeding, o.jobs);
    const auto front = pareto_front(all);
    if (front.empty()) throw SimulatedDeadlock(fmt::format("{}: every candidate of the {} variant deadlocked", file, o.variant));
    const std::string text = o.format == "json" ? report_json(all, front) : report_table(e, v, o.feeding, all, front);
    std::fputs(text.c_str(), stdout);
    return exit_ok;
}

}  // namespace

void register_explore(CLI::App& app, CommandRunner& runner) {
    auto* cmd = app.add_subcommand(
        "explore",
        "Simulate the design space of one variant on its platform: the generated placement folded onto 1 .. the\n"
        "processors it needs, single- and double-buffered, the C004s configured for each; print every candidate\n"
        "(period, latency, lower bound) and mark the Pareto front of processors against period (*). Exhaustive.\n"
        "Example: tsim explore configs/experiments/fast9_puma560.json --variant prediction --jobs 2");
    auto o = std::make_shared<ExploreOptions>();
    cmd->add_option("EXPERIMENT", o->experiment, "experiment file (JSON)")->required();
    cmd->add_option("--variant", o->variant, "the variant explored (its entry in the experiment gives the platform)");
    cmd->add_option("--feeding", o->feeding, "host_fed or free_running")->check(CLI::IsMember({"host_fed", "free_running"}));
    cmd->add_option("--samples", o->samples, "samples simulated per candidate")->check(CLI::Range(4, 1000000));
    cmd->add_option("--jobs", o->jobs, "threads; the output is the same whatever the number")->check(CLI::Range(1, 256));
    cmd->add_option("--format", o->format, "output format")->check(CLI::IsMember({"table", "json"}));
    cmd->callback([&runner, o] { runner = [o] { return explore(*o); }; });
}

}  // namespace tsim::tools
