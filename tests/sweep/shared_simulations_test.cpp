// Runs of a sweep that differ only in dt or the trajectory share one simulation
// (topologies/sweep/include/tsim/sweep/shared_simulations.hpp). What it rests on is checked end to end: a table made with
// sharing is the bytes of one that simulates every run (--no-share), over the variants, both
// feedings, two dt values and two trajectories, so a simulated time that depended on the samples'
// values would make the tables differ; and each run's torques are its own.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <latch>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tsim/sweep/shared_simulations.hpp"
#include "support/scratch_dir.hpp"
#include "support/tsim_process.hpp"
#include "tsim/sweep/sweep.hpp"
#include "tsim/sweep/sweep_systems.hpp"
#include "tsim/sweep/sweep_table.hpp"

namespace {

using tsim::test::read_file;
using tsim::sweep::SharedSimulations;
using tsim::sweep::SimulatedRun;

std::vector<std::vector<std::string>> rows_of(const std::string& table) {
    std::istringstream in(table);
    std::string line;
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) rows.push_back(tsim::sweep::split_csv_line(line));
    return rows;
}

std::string cell(const std::vector<std::vector<std::string>>& rows, std::size_t row, const std::string& column) {
    const auto& header = rows.front();
    const auto at = std::find(header.begin(), header.end(), column);
    if (at == header.end()) throw std::logic_error("no column " + column);
    return rows.at(row).at(static_cast<std::size_t>(at - header.begin()));
}

}  // namespace

TEST_CASE("runs that differ only in dt or the trajectory share one simulation, and the table is the bytes of simulating every run") {
    const tsim::test::ScratchDir s("tsim-shared-simulations");
    // A second motion of the PUMA 560: the shipped one with other amplitudes and phases.
    auto motion = nlohmann::json::parse(read_file(TSIM_SOURCE_DIR "/configs/robots/trajectories/puma560_sinusoid.json"));
    { std::ofstream(s / "original.json") << motion.dump(); }
    for (auto& joint : motion["sinusoid"]) {
        joint["amplitude"] = joint["amplitude"].get<double>() * 0.5;
        joint["phase"] = joint["phase"].get<double>() + 1.0;
    }
    { std::ofstream(s / "other.json") << motion.dump(); }
    { std::ofstream(s / "sweep.json") << R"({"kind": "sweep", "experiment": ")" TSIM_SOURCE_DIR
          R"(/configs/experiments/fast9_puma560.json", "set": {"samples": 6},
          "vary": {"variant": ["prediction", "modified", "wavefront"], "feeding": ["host_fed", "free_running"],
                   "clock_mhz": [20, 25], "dt": [0.001, 0.003], "trajectory": ["original.json", "other.json"]}})"; }
    const auto shared = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "shared.csv", "--jobs", "2"}, s.dir);
    REQUIRE(shared.code == 0);
    // 48 runs over 3 variants x 2 feedings x 2 clocks = 12 systems.
    CHECK(shared.stdout_text.find("48 runs written to " + (s / "shared.csv") + "; 12 simulations") != std::string::npos);
    const auto each = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "each.csv", "--no-share"}, s.dir);
    REQUIRE(each.code == 0);
    CHECK(each.stdout_text.find(" simulations (") == std::string::npos);
    const std::string table = read_file(s / "shared.csv");
    CHECK(table == read_file(s / "each.csv"));

    // Runs 0..3 are one system (dt and trajectory the fastest axes): the same times, their own torques.
    const auto rows = rows_of(table);
    REQUIRE(rows.size() == 49);
    for (std::size_t run = 2; run <= 4; ++run) {
        CHECK(cell(rows, run, "period_s") == cell(rows, 1, "period_s"));
        CHECK(cell(rows, run, "events") == cell(rows, 1, "events"));
        CHECK(cell(rows, run, "tau_error_max_Nm") != cell(rows, 1, "tau_error_max_Nm"));
    }
}

namespace {

// 4 dt x 2 link speeds: runs 0, 2, 4, 6 are system 0, runs 1, 3, 5, 7 system 1.
tsim::sweep::Sweep two_systems() {
    return tsim::sweep::parse_sweep(R"({"kind": "sweep", "experiment": ")" TSIM_SOURCE_DIR
                                         R"(/configs/experiments/fast9_puma560.json",
        "vary": {"dt": [0.001, 0.002, 0.003, 0.004], "link_speed_mbit_s": [10, 20]}})",
                                         TSIM_SOURCE_DIR "/configs/sweeps/test.json");
}

SimulatedRun with_sequential(long long ps) {
    SimulatedRun r;
    r.baseline.period = tsim::kernel::Picoseconds(ps);
    return r;
}

}  // namespace

TEST_CASE("a system is simulated once however many of its runs ask at once, and the others wait for it") {
    const auto sweep = two_systems();
    SharedSimulations shared(tsim::sweep::SweepSystems(sweep, {}, {}));
    std::latch asking(4);
    std::atomic<int> made{0};
    const auto simulate = [&] {
        ++made;
        asking.wait();  // every run has asked before the simulation ends
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        return with_sequential(42);
    };
    std::atomic<int> simulated_here{0};
    std::vector<std::thread> threads;
    for (const std::size_t run : {0, 2, 4, 6})
        threads.emplace_back([&, run] {
            asking.count_down();
            const auto result = shared.get(run, simulate);
            if (result.simulated) ++simulated_here;
            CHECK(result.run->baseline.period == tsim::kernel::Picoseconds(42));
        });
    for (auto& t : threads) t.join();
    CHECK(made == 1);
    CHECK(simulated_here == 1);
    CHECK(shared.simulations() == 1);
}

TEST_CASE("a failed simulation is not shared: each of its system's runs simulates on its own") {
    const auto sweep = two_systems();
    SharedSimulations shared(tsim::sweep::SweepSystems(sweep, {}, {}));
    int made = 0;
    const auto failing = [&]() -> SimulatedRun {
        ++made;
        throw std::runtime_error("trajectory too short");
    };
    CHECK_THROWS_WITH(shared.get(0, failing), "trajectory too short");
    const auto fine = [&] {
        ++made;
        return with_sequential(7);
    };
    CHECK(shared.get(2, fine).simulated);  // run 2 is system 0's too: simulated, not the failure
    CHECK(made == 2);
    // System 1: simulated by its first run, shared by the three others, then forgotten.
    CHECK(shared.get(1, fine).simulated);
    for (const std::size_t run : {3, 5, 7}) CHECK_FALSE(shared.get(run, fine).simulated);
    CHECK(made == 3);
    CHECK(shared.simulations() == 3);
}
