#pragma once
// When a run's samples have settled into their steady state: the test of repetition the steady
// window (steady_window.hpp) and the start-up (variant_run.hpp, Startup) share, on each sample's
// start (its first q leaving the host or a source) and completion (its last tau arriving).
//
// Sample j repeats sample j - c (a cycle of c samples) when both its interval after the sample
// before, done[j] - done[j-1], and its latency, done[j] - start[j], lie within the tolerance of
// sample j - c's. In a steady state the network's state recurs every cycle, and with it the time
// each sample spends in the network, so both repeat. The intervals alone may repeat while the
// latency still moves: samples then leave at a steady rate that the samples entering do not match
// yet (queues are still forming or emptying in the pipelines), and the intervals change once they
// do. So a constant interval with a falling latency is a phase of the start-up, not its end (the
// default job's modified version free running: samples 6 to 15 complete within 0.1% of 442 us
// apart while their latency falls from 1673 to 1431 us; then a cycle of 28,
// topologies/runner/README.md).
#include <cstddef>
#include <optional>
#include <vector>

#include "tsim/kernel/time.hpp"
#include "tsim/runner/variant_run.hpp"

namespace tsim::runner {

// The start and completion time of every sample of a run (index t: sample t).
struct SampleTimes {
    const std::vector<kernel::Picoseconds>& start;
    const std::vector<kernel::Picoseconds>& done;
};

// Whether every sample j = first .. last repeats sample j - cycle (above), each time within
// `tolerance` picoseconds (needs first > cycle).
bool samples_repeat(const SampleTimes& s, std::size_t cycle, std::size_t first, std::size_t last, double tolerance);

// The smallest cycle c (up to 64 samples, and 3c <= t) with which the samples up to t repeat:
// the last 2c each within settle_tolerance of the mean interval of the last c, against the one c
// samples earlier.
std::optional<std::size_t> settling_cycle(const SampleTimes& s, std::size_t t);

// The start-up phase (variant_run.hpp): the first tau, and the first sample from which the
// samples repeat with the smallest cycle the window [begin, end) holds twice, each within
// settle_tolerance of `period` of the one a cycle earlier, up to the drain.
Startup startup_of(const SampleTimes& s, std::size_t begin, std::size_t end, kernel::Picoseconds period);

}  // namespace tsim::runner
