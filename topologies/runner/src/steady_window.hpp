#pragma once
// The steady window: the samples over which the period, latency, breakdown and CPU utilisations
// are taken, found from the intervals between successive samples' completions (the last tau of
// each) as they come in, with every transputer's CPU accounts at both ends of it.
//
// It runs from the first sample at or after `first` at which those intervals repeat (with a cycle
// of one or more samples) to the last whole cycle completed before the drain: before the last
// sample's first q leaves (after that nothing new enters the network, so the samples still in
// flight complete faster), and at most to `last` - 1. A run too short for two cycles of such a
// window falls back to samples first .. last - 1, unchecked for repetition: it may hold the
// pipelines filling, part of a cycle or the drain, and a period below the run's lower bound says
// so (tsim/runner/steady_state.hpp).
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "tsim/kernel/time.hpp"
#include "tsim/runner/variant_run.hpp"
#include "tsim/t805/transputer.hpp"

namespace tsim::runner {

// Every transputer's CPU accounts at one moment, by transputer index.
using AllAccounts = std::vector<std::vector<t805::CpuAccount>>;

// Whether the intervals done[j] - done[j - 1] for j = first .. last each lie within `tolerance`
// picoseconds of the one `cycle` samples earlier (needs first > cycle). The one test of
// repetition both the window and the start-up use.
bool intervals_repeat(const std::vector<kernel::Picoseconds>& done, std::size_t cycle, std::size_t first, std::size_t last,
                      double tolerance);

// The smallest cycle c (up to 64 samples, and 3c <= t) with which the intervals up to sample t
// repeat: the last 2c each within settle_tolerance of the mean of the last c, against the one c
// samples earlier.
std::optional<std::size_t> settling_cycle(const std::vector<kernel::Picoseconds>& done, std::size_t t);

// The start-up phase (variant_run.hpp): the first tau, and the first sample from which the
// intervals repeat with the smallest cycle the window [begin, end) holds twice, each within
// settle_tolerance of `period` of the one a cycle earlier, up to the drain.
Startup startup_of(const std::vector<kernel::Picoseconds>& start, const std::vector<kernel::Picoseconds>& done, std::size_t begin,
                   std::size_t end, kernel::Picoseconds period);

// A window, as samples complete: its first sample (0: not begun), one past its last, its cycle,
// and every transputer's CPU accounts at both ends.
struct Window {
    std::size_t begin = 0, end = 0, cycle = 1;
    AllAccounts start, stop;
    bool closed = false;

    // The CPU time each account of transputer `node` was charged within the window.
    std::vector<t805::CpuAccount> use(std::size_t node) const;
};

// Both candidate windows, the settled one and the fixed first .. last - 1, kept as samples come in.
class SteadyWindow {
public:
    SteadyWindow(std::size_t samples, std::size_t first, std::size_t last) : samples_(samples), first_(first), last_(last) {}

    // The first q of sample t left (once per sample): the last sample's starts the drain.
    void sample_started(std::size_t t);
    // Sample t completed at done[t] (samples complete in order); `accounts` gives the CPUs'
    // accounts now, taken only at a window's ends.
    void completed(std::size_t t, const std::vector<kernel::Picoseconds>& done, const std::function<AllAccounts()>& accounts);
    // The settled window if it holds two whole cycles, else the fixed one.
    const Window& chosen() const noexcept;

private:
    std::size_t samples_, first_, last_;
    Window fixed_, settled_;
};

}  // namespace tsim::runner
