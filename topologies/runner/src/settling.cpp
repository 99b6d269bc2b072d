#include "tsim/runner/settling.hpp"

#include <cmath>

namespace tsim::runner {

using kernel::Picoseconds;

bool samples_repeat(const SampleTimes& s, std::size_t cycle, std::size_t first, std::size_t last, double tolerance) {
    const auto within = [tolerance](Picoseconds a, Picoseconds b) { return std::abs(static_cast<double>((a - b).count())) <= tolerance; };
    const auto interval = [&](std::size_t j) { return s.done[j] - s.done[j - 1]; };
    const auto latency = [&](std::size_t j) { return s.done[j] - s.start[j]; };
    for (std::size_t j = first; j <= last; ++j)
        if (!within(interval(j), interval(j - cycle)) || !within(latency(j), latency(j - cycle))) return false;
    return true;
}

std::optional<std::size_t> settling_cycle(const SampleTimes& s, std::size_t t) {
    constexpr std::size_t max_cycle = 64;
    for (std::size_t c = 1; c <= max_cycle && 3 * c <= t; ++c) {
        const double mean = static_cast<double>((s.done[t] - s.done[t - c]).count()) / static_cast<double>(c);
        if (samples_repeat(s, c, t + 1 - 2 * c, t, settle_tolerance * mean)) return c;
    }
    return std::nullopt;
}

// A cycle counts when the window holds at least two of it; from the window's first sample the
// repetition is followed back as far as it holds.
Startup startup_of(const SampleTimes& s, std::size_t begin, std::size_t end, Picoseconds period) {
    Startup out;
    out.first_tau = s.done[0] - s.start[0];
    const double tolerance = settle_tolerance * static_cast<double>(period.count());
    const std::size_t last = end - 1;
    for (std::size_t c = 1; begin + 2 * c - 1 <= last; ++c) {
        if (!samples_repeat(s, c, begin + c, last, tolerance)) continue;
        std::size_t k = begin;
        while (k > 1 && samples_repeat(s, c, k - 1 + c, k - 1 + c, tolerance)) --k;
        out.cycle = c;
        out.samples_to_settle = k;
        out.settled_at = s.done[k - 1] - s.start[0];
        break;
    }
    return out;
}

}  // namespace tsim::runner
