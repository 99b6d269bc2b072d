// When a run's samples count as settled (tsim/runner/settling.hpp), on constructed sample times:
// a sample repeats the one a cycle earlier only when both its interval after the sample before
// and its latency do, so output intervals that are constant while the latency still falls (the
// pipelines still filling) are not a steady state, and a cycle of two whose latencies repeat is.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "tsim/runner/settling.hpp"

namespace {

using tsim::kernel::Picoseconds;
using tsim::runner::SampleTimes;

constexpr std::int64_t us = 1'000'000;  // picoseconds

// Sample t completes at `done(t)` and started `latency(t)` before.
struct Samples {
    std::vector<Picoseconds> start, done;
    template <class Done, class Latency>
    Samples(std::size_t n, Done done_at, Latency latency) {
        for (std::size_t t = 0; t < n; ++t) {
            done.push_back(Picoseconds{done_at(t) * us});
            start.push_back(done.back() - Picoseconds{latency(t) * us});
        }
    }
    SampleTimes times() const { return {start, done}; }
};

}  // namespace

TEST_CASE("constant intervals with a falling latency have not settled; with a constant latency they have", "[runner][settling]") {
    // Every sample 100 us after the one before; the latency 1000 us from sample 0, or falling by
    // 10 us a sample (10% of the interval, ten times the 1% tolerance) until sample 12, then 880.
    const auto done = [](std::size_t t) { return 5000 + 100 * static_cast<std::int64_t>(t); };
    const Samples steady(20, done, [](std::size_t) { return std::int64_t{1000}; });
    const Samples filling(20, done, [](std::size_t t) { return 1000 - 10 * static_cast<std::int64_t>(t < 12 ? t : 12); });
    // Intervals alone (the same done times) repeat with a cycle of 1 at every t >= 3.
    CHECK(tsim::runner::settling_cycle(steady.times(), 9) == std::optional<std::size_t>(1));
    CHECK(!tsim::runner::settling_cycle(filling.times(), 9));
    // From sample 12 the latency is constant: samples 13 and 14 repeat 12 and 13, so at t = 14
    // (3c = 3 <= 14; samples t - 1, t against t - 2, t - 1) the cycle of one is found.
    CHECK(!tsim::runner::settling_cycle(filling.times(), 13));
    CHECK(tsim::runner::settling_cycle(filling.times(), 14) == std::optional<std::size_t>(1));
    // The start-up of a window [14, 19): followed back, sample j repeats j - 1 for j = 14 and 13
    // but not 12 (its latency 10 us shorter than 11's), so 12 samples pass before it settles.
    const auto s = tsim::runner::startup_of(filling.times(), 14, 19, Picoseconds{100 * us});
    CHECK(s.cycle == std::optional<std::size_t>(1));
    CHECK(s.samples_to_settle == std::optional<std::size_t>(12));
    CHECK(s.settled_at == std::optional<Picoseconds>(filling.done[11] - filling.start[0]));
    const auto all = tsim::runner::startup_of(steady.times(), 10, 19, Picoseconds{100 * us});
    CHECK(all.samples_to_settle == std::optional<std::size_t>(1));
}

TEST_CASE("a cycle of two samples settles when both its intervals and its latencies repeat", "[runner][settling]") {
    // Intervals 80 and 120 us alternately (mean 100); latencies 900 and 950 us alternately: no
    // cycle of one (each differs from the one before by 40% and 5.6%), a cycle of two.
    const auto done = [](std::size_t t) { return 5000 + 100 * static_cast<std::int64_t>(t) + (t % 2 ? -20 : 0); };
    const Samples pairs(20, done, [](std::size_t t) { return std::int64_t{t % 2 ? 900 : 950}; });
    CHECK(tsim::runner::settling_cycle(pairs.times(), 12) == std::optional<std::size_t>(2));
    // The same times with the latency of every third sample 30 us longer: no cycle up to 4 (3c <= 12).
    const Samples odd(20, done, [](std::size_t t) { return std::int64_t{(t % 2 ? 900 : 950) + (t % 3 == 0 ? 30 : 0)}; });
    CHECK(!tsim::runner::settling_cycle(odd.times(), 12));
}
