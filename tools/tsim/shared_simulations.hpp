#pragma once
// Runs of a sweep that simulate the same system share one simulation: runs that differ only in the
// sample period dt or the trajectory (benchmark_1000.json's 25 values of dt over 40 systems, a
// predictor-error study over dt) give the same simulated times, because the model's timing does not
// depend on the values a task computes: each task's generated code is timed once per process, not
// per sample (topologies/runner/src/task_programs.hpp), and a message's size is set by its kind
// (paper Table 2). So the first run of a system is simulated and the others take its times; each
// run's torques are then its own, computed by the dynamics library (library_torques.hpp), which
// gives the simulated network's torques bit for bit. The table is the same bytes either way
// (`tsim sweep --no-share` simulates every run; tests/sweep/shared_simulations_test.cpp compares).
//
// The key is the text of everything the run's experiment reads except dt and the trajectory: the
// experiment document after its edits, and every file it names (platforms, boards, mappings, robot)
// and every hardware file with its overrides, whole. So a key can only be too specific, never
// shared by two systems that differ. The last `capacity` keys are kept (memory stays bounded at any
// sweep size; an evicted system is simulated again, with the same result).
#include <cstddef>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "tsim/formats/experiment.hpp"
#include "tsim/kernel/time.hpp"
#include "tsim/runner/variant_run.hpp"
#include "tsim/sweep/sweep.hpp"

namespace tsim::tools {

// What simulating a run's experiment gives: each variant's run and the sequential baseline's period.
struct SimulatedRun {
    std::vector<topologies::VariantRun> variants;
    sim::Picoseconds sequential;
};

// The text a run's simulation depends on (above): two runs with equal keys simulate the same system.
std::string simulation_key(const topologies::SweepRun& run, const topologies::Experiment& experiment);

class SharedSimulations {
public:
    static constexpr std::size_t default_capacity = 128;
    explicit SharedSimulations(std::size_t capacity = default_capacity) : capacity_(capacity) {}

    struct Result {
        std::shared_ptr<const SimulatedRun> run;
        bool simulated = false;  // by this call; else shared, and the runs' torques are cleared
    };
    // The simulation of `key`: made by `simulate` on this thread if no kept one has that key, else
    // the kept one (waiting while another thread makes it). A failure (a deadlock, bad input) is
    // kept like a result: the same system fails the same way.
    Result get(const std::string& key, const std::function<SimulatedRun()>& simulate);
    // How many simulations get has made.
    std::size_t simulations() const;

private:
    using Kept = std::shared_future<std::shared_ptr<const SimulatedRun>>;
    mutable std::mutex mutex_;
    std::map<std::string, Kept, std::less<>> kept_;
    std::deque<std::string> order_;  // keys, oldest first
    std::size_t capacity_;
    std::size_t simulations_ = 0;
};

}  // namespace tsim::tools
