#pragma once
// Runs of a sweep that simulate the same system share one simulation (which runs those are:
// topologies/sweep/include/tsim/sweep/sweep_systems.hpp). The first of a system's runs to get here simulates it; the
// others take its times, and each run's torques are its own, computed by the dynamics library
// (library_torques.hpp), which gives the simulated network's torques bit for bit. So the table is
// the same bytes as with every run simulated (`tsim sweep --no-share`;
// tests/sweep/shared_simulations_test.cpp compares them). A simulation is kept until the last of
// its system's runs has taken it, so each system is simulated once and the count of simulations
// does not depend on --jobs; a failed one (bad input, a deadlock) is not kept, each run then
// simulates and fails on its own, as without sharing.
#include <cstddef>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "tsim/kernel/time.hpp"
#include "tsim/runner/sequential_baseline.hpp"
#include "tsim/runner/variant_run.hpp"
#include "tsim/sweep/sweep_systems.hpp"

namespace tsim::sweep {

// What simulating a run's experiment gives: each variant's run and the speedup's sequential
// baseline (sequential_baseline.hpp).
struct SimulatedRun {
    std::vector<runner::VariantRun> variants;
    runner::SequentialBaseline baseline;
};

class SharedSimulations {
public:
    explicit SharedSimulations(sweep::SweepSystems systems) : systems_(std::move(systems)) {}

    struct Result {
        std::shared_ptr<const SimulatedRun> run;
        bool simulated = false;  // by this call; else shared, and the runs' torques are cleared
    };
    // The simulation of the system of run `index`: made by `simulate` on this thread, or the one
    // another of the system's runs made (waiting while it is made).
    Result get(std::size_t index, const std::function<SimulatedRun()>& simulate);
    // How many simulations get has made.
    std::size_t simulations() const;
    const sweep::SweepSystems& systems() const noexcept { return systems_; }

private:
    using Made = std::shared_future<std::shared_ptr<const SimulatedRun>>;  // nullptr: it failed
    struct Kept {
        Made made;
        std::size_t runs_left = 0;  // runs of the system still to take it
    };
    Result own(const std::function<SimulatedRun()>& simulate);

    sweep::SweepSystems systems_;
    mutable std::mutex mutex_;
    std::map<std::size_t, Kept> kept_;  // by system
    std::size_t simulations_ = 0;
};

}  // namespace tsim::sweep
