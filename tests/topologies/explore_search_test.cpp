// The search of `tsim explore` (search.hpp) and the best written as files (candidate_files.hpp):
// within the budget it runs the whole space; beyond it, exactly the budget, the variant's own
// layout first, the same candidates whatever the threads; the best is the smallest objective of
// what ran (found here by a plain scan), and its bound the smallest of theirs, each at least its
// busiest processor's compute and at most its period; the files of a candidate, read back as an
// experiment and run the ordinary way, give exactly its period (both from simulated events).
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "runner_test_support.hpp"
#include "support/scratch_dir.hpp"
#include "tsim/explore/candidate_variant.hpp"
#include "tsim/explore/candidate_files.hpp"
#include "tsim/explore/search.hpp"

using namespace tsim::formats;
using namespace tsim::network;
using namespace tsim::runner;
using namespace tsim::explore;
using tsim::kernel::Picoseconds;
using tsim::test::source_path;

namespace {

struct Setup {
    std::string file = source_path("configs/experiments/fast9_puma560.json");
    nlohmann::json document = load_json_file(file);
    Experiment experiment = read_experiment(document, file);
    tsim::dynamics::Robot robot = load_robot(experiment.robot_path);
    HardwareSet hardware = load_hardware(experiment);
    const VariantSpec& prediction() const { return experiment.variants[1]; }
};

// A candidate's files written to `dir` and read back as an experiment, the ordinary way.
Experiment written_back(const CandidateFiles& files, const tsim::test::ScratchDir& dir) {
    std::ofstream(dir / candidate_platform_file) << files.platform.dump();
    std::ofstream(dir / candidate_mapping_file) << files.mapping.dump();
    std::ofstream(dir / candidate_experiment_file) << files.experiment.dump();
    const std::string path = dir / candidate_experiment_file;
    return read_experiment(load_json_file(path), path);
}

// The largest sum over one processor of t(F_i) and t(B_i), by the candidate's explicit mapping.
Picoseconds busiest_processor_compute(const Setup& s, const Evaluated& e) {
    const VariantSpec v = candidate_variant(s.prediction(), e.candidate, s.robot.joints());
    std::map<std::string, Picoseconds> on;
    for (const MappingEntry& m : v.mapping.entries) {
        const std::size_t i = m.task.joint - 1;
        if (m.task.kind == TaskKind::forward) on[m.processor] += e.run->components.forward.at(i);
        if (m.task.kind == TaskKind::backward) on[m.processor] += e.run->components.backward.at(i);
    }
    Picoseconds most;
    for (const auto& [processor, compute] : on) most = std::max(most, compute);
    return most;
}

// The experiment's 20 samples: fewer leave too short a steady window (at 8 some periods fall below
// the bound, the start-up not yet over).
constexpr std::size_t samples = 20;

}  // namespace

TEST_CASE("a space within the budget is searched exhaustively", "[explore][slow]") {
    const Setup s;
    // On one Fast9: 2 x (9 + 8 + ... + 4) = 78 placements, each with F_i and B_i sharing a
    // processor, so each at three priorities and, every task low, with B spawned first: 312 candidates.
    const VariantSpec& modified = s.experiment.variants[2];
    REQUIRE(modified.variant == Variant::modified);
    const SearchResult r = search({s.experiment, modified, s.robot, s.hardware, samples, Feeding::free_running, 2}, {Objective::period, 312, 1});
    CHECK(r.exhaustive);
    CHECK(r.space == 312);
    CHECK(r.evaluated.size() == 312);
}

TEST_CASE("beyond the budget the search runs exactly the budget, the variant's own layout first, whatever the threads",
          "[explore]") {
    const Setup s;
    const SearchLimits limits{Objective::period, 7, 5};
    const auto one = search({s.experiment, s.prediction(), s.robot, s.hardware, samples, Feeding::free_running, 1}, limits);
    const auto two = search({s.experiment, s.prediction(), s.robot, s.hardware, samples, Feeding::free_running, 2}, limits);
    CHECK_FALSE(one.exhaustive);
    REQUIRE(one.evaluated.size() == 7);
    REQUIRE(two.evaluated.size() == 7);
    std::size_t own_layout = 0;
    for (std::size_t k = 0; k < 7; ++k) {
        const Candidate& c = one.evaluated[k].candidate;
        CHECK(c == two.evaluated[k].candidate);  // every field: P, start, buffering, priority, boards, order, layout
        REQUIRE(one.evaluated[k].run.has_value() == two.evaluated[k].run.has_value());
        if (one.evaluated[k].run) CHECK(one.evaluated[k].run->period == two.evaluated[k].run->period);
        if (c.layout == Layout::folded && c.processors == 12 && c.start == 0) ++own_layout;
    }
    CHECK(own_layout == 2);
    CHECK(one.front == two.front);
}

TEST_CASE("the best of the search is the smallest objective among the candidates that ran", "[explore][slow]") {
    const Setup s;
    for (const Objective objective : {Objective::period, Objective::latency}) {
        const auto r = search({s.experiment, s.prediction(), s.robot, s.hardware, samples, Feeding::free_running, 2}, {objective, 200, 1});
        REQUIRE(!r.front.empty());
        const auto& best = *r.evaluated[r.front.back()].run;
        std::optional<Picoseconds> smallest_bound;
        for (const auto& e : r.evaluated)
            if (e.run) {
                CHECK(objective_of(best, objective) <= objective_of(*e.run, objective));
                // Each run's bound against what it is made of: at least the compute of its busiest
                // processor (the sum of t(F_i), t(B_i) of the tasks its mapping puts there, added here
                // from the run's component times), and a lower bound of the simulated period.
                CHECK(e.run->bound >= busiest_processor_compute(s, e));
                CHECK(e.run->period >= e.run->bound);
                if (!smallest_bound || e.run->bound < *smallest_bound) smallest_bound = e.run->bound;
            }
        REQUIRE(smallest_bound.has_value());
        CHECK(r.bound == *smallest_bound);
    }
}

TEST_CASE("a candidate written as files runs under the ordinary experiment reader with exactly its period", "[explore]") {
    const Setup s;
    const tsim::test::ScratchDir dir("explore_files");
    // Of every dimension: start, buffering, priorities on shared processors, one board or two, B
    // tasks spawned first.
    const Candidate candidates[] = {
        {.processors = 12, .buffering = Buffering::double_, .start = 0},
        {.processors = 12, .buffering = Buffering::double_, .start = 4},
        {.processors = 5, .buffering = Buffering::double_, .start = 2},
        {.processors = 8, .buffering = Buffering::single, .start = 0},
        {.processors = 8, .buffering = Buffering::double_, .start = 1, .priority = SharedPriority::forward, .boards = 1},
        {.processors = 5, .buffering = Buffering::double_, .start = 0, .priority = SharedPriority::backward, .boards = 1},
        {.processors = 10, .buffering = Buffering::double_, .start = 5, .priority = SharedPriority::forward, .boards = 2},
        {.processors = 6, .buffering = Buffering::double_, .start = 0, .boards = 1, .order = SharedOrder::backward_first},
        {.processors = 4, .buffering = Buffering::single, .start = 1, .boards = 1, .order = SharedOrder::backward_first},
    };
    for (const Candidate& c : candidates) {
        const VariantSpec v = candidate_variant(s.prediction(), c, s.robot.joints());
        const VariantRun ran = run_variant(
            {.experiment = s.experiment, .variant = v, .robot = s.robot, .hardware = s.hardware, .samples = samples, .feeding = Feeding::free_running});
        const CandidateFiles files = candidate_files(s.document, s.experiment, v, samples, dir.dir.string());
        const Experiment back = written_back(files, dir);
        REQUIRE(back.variants.size() == 1);
        CHECK_FALSE(back.variants[0].platform.crossbars_auto);
        CHECK(back.samples == samples);
        const auto back_robot = load_robot(back.robot_path);
        const auto back_hardware = load_hardware(back);
        const VariantRun again = run_variant({.experiment = back, .variant = back.variants[0], .robot = back_robot, .hardware = back_hardware,
                                              .samples = back.samples, .feeding = Feeding::free_running});
        INFO("candidate of " << c.processors << " processors, " << to_string(c.buffering) << ", high " << to_string(c.priority) << ", "
                             << c.boards << " boards, " << to_string(c.order));
        // The written mapping keeps the order of the entries (the spawn order): B first lists a B task first.
        CHECK((files.mapping["tasks"][0]["task"].get<std::string>()[0] == 'B') == (c.order == SharedOrder::backward_first));
        CHECK(back.variants[0].platform.processors.size() == v.platform.processors.size());
        CHECK(back.variants[0].platform.connections.size() == v.platform.connections.size());
        CHECK(again.period == ran.period);
        CHECK(again.latency == ran.latency);
        CHECK(again.processors == ran.processors);
    }
}

TEST_CASE("spawning a processor's B tasks first changes no run, and a B-first candidate's files keep the order",
          "[explore][order]") {
    // Each task's loop begins with an input, so the spawn order of the tasks sharing a processor
    // only decides whose first instructions run first: each then waits for its input, and the
    // ready queue follows the order the inputs arrive in. No candidate of the shipped experiments'
    // spaces runs differently B first (every F-first/B-first pair `tsim explore --budget 400
    // --climb 0` simulates, fed both ways: topologies/explore/README.md, "The spawn order"); here the
    // wavefront on 3 processors (double-buffered, host fed), the default job's modified version
    // on 3 (free running) and its sequential version (host fed). The written mapping lists the B
    // tasks first, and run from the files it gives exactly the B-first run.
    const std::string file = source_path("configs/experiments/fast9_puma560_wavefront.json");
    const nlohmann::json document = load_json_file(file);
    const Experiment e = read_experiment(document, file);
    const auto robot = load_robot(e.robot_path);
    const auto hardware = load_hardware(e);
    REQUIRE(e.variants[0].variant == Variant::sequential);
    REQUIRE(e.variants[2].variant == Variant::modified);
    REQUIRE(e.variants[3].variant == Variant::wavefront);
    const std::tuple<std::size_t, Candidate, Feeding> cases[] = {
        {3, Candidate{.processors = 3, .buffering = Buffering::double_, .start = 0, .boards = 1}, Feeding::host_fed},
        {2, Candidate{.processors = 3, .buffering = Buffering::single, .start = 0, .boards = 1}, Feeding::free_running},
        {0, Candidate{.processors = 1, .buffering = Buffering::single, .start = 0, .boards = 1}, Feeding::host_fed}};
    for (auto [variant, c, feeding] : cases) {
        const VariantSpec& base = e.variants[variant];
        INFO(to_string(base.variant) << " on " << c.processors << " processors, " << to_string(feeding));
        const VariantRun f_first = run_variant({.experiment = e, .variant = candidate_variant(base, c, 6), .robot = robot,
                                                .hardware = hardware, .samples = e.samples, .feeding = feeding});
        c.order = SharedOrder::backward_first;
        const VariantSpec v = candidate_variant(base, c, 6);
        const VariantRun b_first =
            run_variant({.experiment = e, .variant = v, .robot = robot, .hardware = hardware, .samples = e.samples, .feeding = feeding});
        CHECK(b_first.period == f_first.period);
        CHECK(b_first.latency == f_first.latency);
        CHECK(b_first.first_sample == f_first.first_sample);
        const tsim::test::ScratchDir dir("explore_files_order");
        const CandidateFiles files = candidate_files(document, e, v, e.samples, dir.dir.string());
        CHECK(files.mapping["tasks"][0]["task"].get<std::string>()[0] == 'B');
        const Experiment back = written_back(files, dir);
        REQUIRE(back.variants.size() == 1);
        const auto back_robot = load_robot(back.robot_path);
        const auto back_hardware = load_hardware(back);
        const VariantRun again = run_variant({.experiment = back, .variant = back.variants[0], .robot = back_robot,
                                              .hardware = back_hardware, .samples = back.samples, .feeding = feeding});
        CHECK(again.period == b_first.period);
        CHECK(again.latency == b_first.latency);
    }
}
