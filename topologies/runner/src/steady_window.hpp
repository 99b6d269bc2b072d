#pragma once
// The steady window: the samples over which the period, latency, breakdown and CPU utilisations
// are taken, found from the samples' starts and completions (the last tau of each) as they come
// in, with every transputer's CPU accounts at both ends of it.
//
// It runs from the first sample at or after `first` at which the samples repeat (with a cycle of
// one or more samples: their intervals and latencies, settling.hpp) to the last whole cycle
// completed before the drain: before the last sample's first q leaves (after that nothing new enters the network, so the samples still in
// flight complete faster), and at most to `last` - 1. A run too short for two cycles of such a
// window falls back to samples first .. last - 1, unchecked for repetition: it may hold the
// pipelines filling, part of a cycle or the drain, and a period below the run's lower bound says
// so (tsim/runner/steady_state.hpp).
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "tsim/kernel/time.hpp"
#include "tsim/runner/settling.hpp"
#include "tsim/runner/variant_run.hpp"
#include "tsim/t805/transputer.hpp"

namespace tsim::runner {

// Every transputer's CPU accounts at one moment, by transputer index.
using AllAccounts = std::vector<std::vector<t805::CpuAccount>>;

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
    // Sample t completed at times.done[t] (samples complete in order); `accounts` gives the CPUs'
    // accounts now, taken only at a window's ends.
    void completed(std::size_t t, const SampleTimes& times, const std::function<AllAccounts()>& accounts);
    // The settled window if it holds two whole cycles, else the fixed one.
    const Window& chosen() const noexcept;

private:
    std::size_t samples_, first_, last_;
    Window fixed_, settled_;
};

}  // namespace tsim::runner
