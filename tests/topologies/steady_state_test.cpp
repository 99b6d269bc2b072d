// A run's steady state judged by its own lower bound (tsim/runner/steady_state.hpp): no steady
// state's period is below the bound, so a run too short to settle is flagged as not steady, the
// same run long enough is not, and every shipped experiment settles in its own samples.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "runner_test_support.hpp"
#include "tsim/runner/sequential_baseline.hpp"
#include "tsim/runner/steady_state.hpp"

using namespace tsim::formats;
using namespace tsim::runner;
using tsim::test::experiment_json;
using tsim::test::experiment_of;
using tsim::test::run_experiment;
using tsim::test::source_path;

// By hand: the sequential version on one T805 completes its samples in pairs, so the intervals
// between successive samples repeat with a cycle of two, one short and one long (the 20-sample
// run's settle cycle). In 10 samples no window of two whole cycles fits between the start-up and
// the drain, so the run falls back to samples [5, 8): three intervals, two of them short, whose
// mean is below the mean of a whole cycle and below the bound N(t(F_i) + t(B_i)) = 6 x (209.90 +
// 152.65) = 2175.30 us of one CPU computing every task. 20 and 80 samples measure whole cycles.
TEST_CASE("a run too short to reach its steady state is flagged, the same run with more samples is not", "[steady][runner]") {
    const Experiment e = experiment_of(experiment_json(nlohmann::json::object()));
    for (const Feeding feeding : {Feeding::host_fed, Feeding::free_running}) {
        INFO(to_string(feeding));
        const auto short_runs = run_experiment(e, 10, feeding).runs;
        const auto runs_20 = run_experiment(e, 20, feeding).runs;
        const auto runs_80 = run_experiment(e, 80, feeding).runs;
        REQUIRE(short_runs.front().variant == Variant::sequential);
        const VariantRun& s = short_runs.front();
        CHECK(runs_20.front().startup.cycle == std::optional<std::size_t>(2));
        CHECK(s.window_end - s.window_begin == 3);
        CHECK(s.bound == tsim::kernel::Picoseconds(2'175'300'000));
        CHECK(s.period < s.bound);
        CHECK_FALSE(steady(s));
        const std::string message = not_steady_message(s);
        CHECK(message.rfind("sequential (" + std::string(to_string(feeding)) + "): period ", 0) == 0);
        CHECK(message.find("is below its lower bound 2175.30 us") != std::string::npos);
        CHECK(message.find("10 samples do not reach a steady state (steady window: samples [5, 8))") != std::string::npos);
        for (const auto& runs : {runs_20, runs_80})
            for (const VariantRun& r : runs) {
                INFO(to_string(r.variant) << ", " << r.samples << " samples");
                CHECK(steady(r));
            }
    }
}

// The speedup's baseline when the experiment lists no sequential variant is a run of its own,
// judged as every run: the same sequential version on one T805 as above, so flagged at 10 samples
// and not at 20. A listed sequential variant is the baseline, with no run of its own.
TEST_CASE("a speedup's hidden sequential baseline too short to reach its steady state is flagged", "[steady][runner]") {
    const Experiment e = experiment_of(experiment_json({{"variants", {"modified"}}}));
    REQUIRE(e.variants.size() == 1);
    const tsim::dynamics::Robot robot = load_robot(e.robot_path);
    const tsim::network::HardwareSet hardware = load_hardware(e);
    const std::vector<tsim::kernel::Picoseconds> periods{tsim::kernel::Picoseconds(1)};  // the modified run's: not used
    for (const Feeding feeding : {Feeding::host_fed, Feeding::free_running}) {
        INFO(to_string(feeding));
        const SequentialBaseline too_short = sequential_baseline(e, periods, robot, hardware, 10, feeding);
        REQUIRE(too_short.simulated);
        CHECK(too_short.period == too_short.simulated->period);
        CHECK(too_short.simulated->bound == tsim::kernel::Picoseconds(2'175'300'000));
        CHECK_FALSE(steady(*too_short.simulated));
        CHECK(not_steady_message(*too_short.simulated, true)
                  .rfind("the speedup's baseline, sequential (" + std::string(to_string(feeding)) + "): period ", 0) == 0);
        const SequentialBaseline settled = sequential_baseline(e, periods, robot, hardware, 20, feeding);
        REQUIRE(settled.simulated);
        CHECK(steady(*settled.simulated));
    }
    const Experiment listed = experiment_of(experiment_json({{"variants", {"sequential", "modified"}}}));
    const std::vector<tsim::kernel::Picoseconds> listed_periods{tsim::kernel::Picoseconds(7), tsim::kernel::Picoseconds(9)};
    const SequentialBaseline b = sequential_baseline(listed, listed_periods, robot, hardware, 10, Feeding::host_fed);
    CHECK(b.period == tsim::kernel::Picoseconds(7));
    CHECK_FALSE(b.simulated);
}

// The invariant on what ships: every variant of every experiment in configs/experiments, run with
// its own samples and fed both ways, has a period at least its bound (so `tsim run` prints no
// warning for any of them).
TEST_CASE("every shipped experiment reaches its steady state in its own samples", "[steady][runner][slow]") {
    std::size_t experiments = 0;
    for (const auto& entry : std::filesystem::directory_iterator(source_path("configs/experiments"))) {
        if (entry.path().extension() != ".json") continue;
        ++experiments;
        const Experiment e = read_experiment(load_json_file(entry.path().string()), entry.path().string());
        for (const Feeding feeding : {Feeding::host_fed, Feeding::free_running})
            for (const VariantRun& r : run_experiment(e, e.samples, feeding).runs) {
                INFO(entry.path().filename().string() << " " << to_string(r.variant) << " " << to_string(r.buffering) << " "
                                                      << to_string(feeding));
                CHECK(steady(r));
            }
    }
    CHECK(experiments >= 5);
}
