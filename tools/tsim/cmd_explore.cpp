// tsim explore EXPERIMENT: searches the design space of one variant of an experiment on its
// platform (topologies/explore: the generated placement folded onto 1 .. the needed processors,
// single- and double-buffered, priorities on shared processors, the number of boards, the C004s
// configured for each), every candidate it takes
// simulated, within a budget of runs (exhaustive when the space is within it, a seeded local
// search beyond: search.hpp); prints the candidates, the Pareto front of processors against the
// objective and the best, and with --out writes the best as files `tsim run` reproduces and keeps
// every candidate simulated in DIR's records (records.hpp: a rerun resumes from them, --shard k/n
// splits the candidates between runs sharing DIR). --set edits the experiment as tsim run's. A
// progress bar goes to stderr when it is a terminal.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "command.hpp"
#include "output_file.hpp"
#include "progress_bar.hpp"
#include "tsim/explore/candidate_variant.hpp"
#include "tsim/explore/climb.hpp"
#include "tsim/explore/explore_files.hpp"
#include "tsim/explore/explore_report.hpp"
#include "tsim/explore/candidate_files.hpp"
#include "tsim/explore/records.hpp"
#include "tsim/explore/search.hpp"
#include "tsim/formats/config_files.hpp"
#include "tsim/formats/fingerprint.hpp"
#include "tsim/formats/robot_json.hpp"
#include "tsim/runner/experiment_runner.hpp"

namespace tsim::tools {

namespace {

namespace fs = std::filesystem;
using namespace tsim::formats;
using namespace tsim::network;
using namespace tsim::runner;
using namespace tsim::sweep;
using namespace tsim::explore;

struct ExploreOptions {
    std::string experiment;
    std::string variant = "prediction";
    std::string objective = "period";
    std::string feeding = "free_running";
    std::size_t samples = 0;  // 0: the experiment's
    std::size_t budget = 200;
    std::uint64_t seed = 1;
    unsigned jobs = 1;
    std::string out;
    std::string format = "table";
    std::string shard = "1/1";
    std::vector<std::string> settings;  // --set KEY=VALUE, as tsim run's
    std::size_t climb = default_climb_runs;  // --climb RUNS: 0, no climb
};

const VariantSpec& chosen_variant(const Experiment& e, const std::string& name) {
    const auto v = parse_variant(name);
    if (!v) throw InputError("--variant", name, "expected sequential, prediction, modified or wavefront");
    for (const auto& spec : e.variants)
        if (spec.variant == *v) return spec;
    throw InputError("--variant", name, fmt::format("experiment {} has no {} variant", e.name, name));
}

Objective parse_objective(const std::string& name) {
    if (name == "period") return Objective::period;
    if (name == "latency") return Objective::latency;
    throw InputError("--objective", name, "expected period or latency");
}

Feeding feeding_option(const std::string& name) {
    if (const auto f = parse_feeding(name)) return *f;
    throw InputError("--feeding", name, "expected host_fed or free_running");
}

// A shard that stopped for want of the other shards' results: what it did, on one line.
int report_stopped_shard(const ExploreOptions& o, const CandidateRecords& records, std::size_t simulated) {
    const std::string text = o.format == "json" ? stopped_shard_json(o.shard, records, simulated)
                                                : stopped_shard_text(o.shard, o.out, records, simulated);
    std::fputs(text.c_str(), stdout);
    return exit_ok;
}

// The three files in `dir`, each through a temporary file renamed onto it once all are written.
void write_candidate(const std::string& dir, const CandidateFiles& files) {
    std::error_code ec;
    fs::create_directory(dir, ec);
    if (ec) throw InputError("--out", dir, "cannot make the folder: " + ec.message());
    OutputFile platform((fs::path(dir) / candidate_platform_file).string());
    OutputFile mapping((fs::path(dir) / candidate_mapping_file).string());
    OutputFile experiment((fs::path(dir) / candidate_experiment_file).string());
    platform.stream() << files.platform.dump(2) << "\n";
    mapping.stream() << files.mapping.dump(2) << "\n";
    experiment.stream() << files.experiment.dump(2) << "\n";
    platform.commit();
    mapping.commit();
    experiment.commit();
}

int explore(const ExploreOptions& o) {
    const Objective objective = parse_objective(o.objective);
    const Feeding feeding = feeding_option(o.feeding);
    if (o.budget == 0) throw InputError("--budget", "0", "must be at least 1 (the candidates simulated)");
    const Shard shard = parse_shard(o.shard);
    if (!shard.whole() && o.out.empty()) throw InputError("--shard", o.shard, "needs --out DIR, where the shards keep their results");
    if (!o.out.empty()) check_out_dir(o.out);
    const std::string file = locate("", o.experiment);
    const auto document = edited_document(o.settings, file);
    const Experiment e = read_experiment(document, file);
    const VariantSpec& v = chosen_variant(e, o.variant);
    const dynamics::Robot robot = load_robot(e.robot_path);
    const HardwareSet hardware = load_hardware(e);
    const std::size_t samples = o.samples == 0 ? e.samples : o.samples;
    const SearchLimits limits{objective, o.budget, o.seed};
    std::unique_ptr<CandidateRecords> records;
    const auto space = design_space(v, robot.joints());
    std::size_t simulated = 0;
    RoundEvaluator evaluator;
    if (!o.out.empty()) {
        make_out_dir(o.out);
        const RecordSettings settings{o.experiment, fingerprint(search_inputs(document, e, v)), o.variant, o.objective, o.feeding,
                                      o.budget, o.seed, samples};
        records = std::make_unique<CandidateRecords>(o.out, settings, shard, space);
        evaluator = records_evaluator(*records, shard, 2 * std::size_t{o.jobs}, simulated);
    }
    ProgressBar bar(::isatty(STDERR_FILENO) != 0);
    // A shard simulates only the candidates of its indices: of the n the search may run, its share.
    const SearchResult result = search({e, v, robot, hardware, samples, feeding, o.jobs}, limits,
                                       [&bar, shard](std::size_t d, std::size_t n) { bar.update(d, std::max(d, shard.size(n))); },
                                       evaluator);
    bar.finish();
    if (!result.complete) return report_stopped_shard(o, *records, simulated);
    if (result.front.empty())
        throw SimulatedDeadlock(fmt::format("{}: every candidate of the {} variant that was simulated deadlocked", file, o.variant));
    std::optional<ClimbResult> climbed;
    if (o.climb > 0) climbed = climb({e, v, robot, hardware, samples, feeding, o.jobs}, result.evaluated, objective, o.climb);
    ExploreReport rep{e, v, o.objective, o.feeding, o.climb, limits, result, std::move(climbed), {}, ""};
    rep.best = best_variant(v, result, rep.climbed, objective, robot.joints(), e.algorithm);
    rep.other_feeding_deadlocks = other_feeding_deadlocks({e, v, robot, hardware, samples, feeding, o.jobs}, rep.best);
    if (!o.out.empty()) {
        write_candidate(o.out, candidate_files(document, e, rep.best, samples, o.out));
        rep.written = (fs::path(o.out) / candidate_experiment_file).string();
    }
    const std::string text = o.format == "json" ? explore_json(rep) : explore_table(rep);
    std::fputs(text.c_str(), stdout);
    // tsim run runs every variant both ways: a best that deadlocks the other way makes it exit 3.
    if (rep.other_feeding_deadlocks)
        std::fprintf(stderr, "tsim explore: warning: the best deadlocks %s, so tsim run%s exits 3 on it (it runs both feedings); "
                     "double buffering or another placement may avoid that\n",
                     feeding == Feeding::host_fed ? "free running" : "fed by the host",
                     rep.written.empty() ? "" : (" " + rep.written).c_str());
    return exit_ok;
}

}  // namespace

void register_explore(CLI::App& app, CommandRunner& runner) {
    auto* cmd = app.add_subcommand(
        "explore",
        "Search the design space of one variant on its platform for the best network: the generated placement\n"
        "folded onto 1 .. the processors it needs, laid from every position of the pipeline order (start), single-\n"
        "and double-buffered; where tasks share a processor, with none, its F tasks or its B tasks at high priority\n"
        "(column high: -, F, B), and with every task low its B tasks spawned before its F tasks (column first: F, as\n"
        "generated mappings, or B; the first spawned runs first when both are ready); on a platform of several\n"
        "boards, on the 1 .. all boards nearest the host along the cables (column boards); for the prediction\n"
        "version also split placements (column layout: folded, or splitF+B: F_1..F_N folded onto F processors,\n"
        "then B_N..B_1 onto the next B) and wrapped ones (wrapJ: B_1..B_J, F_1..F_N, B_N..B_J+1, one task per\n"
        "processor); the C004s configured for each.\n"
        "Every candidate searched is simulated. Exhaustive when the space has at most --budget candidates;\n"
        "beyond, a seeded local search (the variant's own layout, then the neighbours of the Pareto front, then\n"
        "picks drawn with --seed). Prints the candidates (period, latency, formula, ratio, lower bound), marks the\n"
        "Pareto front of processors against the objective (*), and the best; --out DIR writes the best as\n"
        "DIR/platform.json, DIR/mapping.json and DIR/experiment.json, which `tsim run DIR/experiment.json` runs\n"
        "with exactly the period found, and keeps every candidate simulated in DIR/explore-records*.jsonl as it goes:\n"
        "rerun with the same options, it resumes from them (same output, nothing simulated twice); --shard k/n\n"
        "splits the candidates between runs sharing DIR; --set KEY=VALUE edits the experiment (another platform).\n"
        "Then it climbs from the best candidates, for --climb RUNS (default 1000) more runs, over placements the\n"
        "space does not hold (every swap of two tasks' processors, every move of a task to an unused one); the best\n"
        "printed and written is the best found, climbs included. Not searched: crossbar settings other than the\n"
        "greedy's (topologies/explore/README.md, \"The design space\").\n"
        "Example: tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running\n"
        "         --budget 200 --jobs 2 --seed 1 --out best");
    auto o = std::make_shared<ExploreOptions>();
    cmd->add_option("EXPERIMENT", o->experiment, "experiment file (JSON)")->required();
    cmd->add_option("--variant", o->variant, "the variant explored (default prediction; its entry in the experiment gives the platform)");
    cmd->add_option("--objective", o->objective, "period or latency: what the front and the best minimise (default period)");
    cmd->add_option("--feeding", o->feeding, "host_fed or free_running: how every candidate is fed (default free_running)");
    cmd->add_option("--budget", o->budget, "at most this many candidates simulated (default 200, at least 1)");
    cmd->add_option("--seed", o->seed, "seed of the heuristic's picks (default 1; used only when the space exceeds the budget)");
    cmd->add_option("--samples", o->samples, "samples simulated per candidate (default: the experiment's)")->check(CLI::Range(4, 1000000));
    cmd->add_option("--jobs", o->jobs, "threads; the output is the same whatever the number")->check(CLI::Range(1, 256));
    cmd->add_option("--out", o->out, "write the best as platform, mapping and experiment files in this folder (made if missing),\n"
                                     "and keep every candidate simulated in its records there (a rerun resumes from them)");
    cmd->add_option("--climb", o->climb, "after the search, climb from its best candidates for at most this many more runs: each\n"
                                         "climb tries swaps of two tasks' processors and moves of a task to an unused one, and moves\n"
                                         "to a better one (placements outside the space; default 1000, 0: no climb); the best is the\n"
                                         "best found, climbs included (topologies/explore/README.md, \"The climb\")")
        ->check(CLI::Range(std::size_t{0}, std::size_t{1000000}));
    cmd->add_option("--format", o->format, "output format")->check(CLI::IsMember({"table", "json"}));
    cmd->add_option("--set", o->settings, "KEY=VALUE: change the experiment before it is read (repeatable), as tsim run's,\n"
                                          "e.g. variants.1.platform=fast9x3 (the prediction entry of the default job on three boards)");
    cmd->add_option("--shard", o->shard, "k/n: simulate only the candidates whose index i in the design space has i % n == k - 1,\n"
                                         "keeping them in --out DIR; a shard stops at the first round that needs another's results\n"
                                         "(topologies/explore/README.md, \"Resuming and sharding\")");
    cmd->callback([&runner, o] { runner = [o] { return explore(*o); }; });
}

}  // namespace tsim::tools
