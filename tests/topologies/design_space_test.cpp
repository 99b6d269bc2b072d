// The design space of `tsim explore` (design_space.hpp): its size, that its unfolded candidate is
// the generated mapping (the same period, found by another path), that the results do not depend
// on the number of threads, and that the Pareto front is exactly the non-dominated points.
#include <catch2/catch.hpp>

#include "runner_test_support.hpp"
#include "tsim/explore/design_space.hpp"

using namespace tsim::topologies;
using tsim::topologies::test::experiment_of;
using tsim::topologies::test::experiment_json;

namespace {

struct Setup {
    Experiment experiment;
    tsim::dynamics::Robot robot;
    HardwareSet hardware;
};

Setup default_job() {
    Setup s{experiment_of(experiment_json(nlohmann::json::object())), {}, {}};
    s.robot = load_robot(s.experiment.robot_path);
    s.hardware = load_hardware(s.experiment);
    return s;
}

}  // namespace

TEST_CASE("the design space folds onto 1 .. the needed processors from every start, each single- and double-buffered",
          "[explore]") {
    // Hand counts: P processors on a platform of M start at 0 .. M - P.
    CHECK(design_space(Variant::prediction, 6, 18).size() == 2 * (18 + 17 + 16 + 15 + 14 + 13 + 12 + 11 + 10 + 9 + 8 + 7));
    CHECK(design_space(Variant::prediction, 6, 9).size() == 2 * (9 + 8 + 7 + 6 + 5 + 4 + 3 + 2 + 1));
    CHECK(design_space(Variant::modified, 6, 9).size() == 2 * (9 + 8 + 7 + 6 + 5 + 4));
    CHECK(design_space(Variant::sequential, 6, 9).size() == 2 * 9);
}

TEST_CASE("a candidate laid from a later start puts its first task there and keeps the pipeline's order", "[explore]") {
    const Setup s = default_job();
    const VariantSpec& prediction = s.experiment.variants[1];
    // fast9x2's pipeline order is a.T0 .. a.T8, b.T0 .. b.T8 (the cable a.T8.2 - b.T0.1).
    const VariantSpec v = candidate_variant(prediction, {12, Buffering::double_, 3}, 6);
    CHECK(start_processor(prediction.platform, 3) == "a.T3");
    REQUIRE(v.mapping.entries.size() == 12);
    CHECK(v.mapping.entries[0].processor == "a.T3");   // F1, slot 0
    CHECK(v.mapping.entries[6].processor == "a.T4");   // B1, slot 1
    CHECK(v.mapping.entries[5].processor == "b.T4");   // F6, slot 10: position 13
    CHECK(v.mapping.entries[11].processor == "b.T5");  // B6, slot 11: position 14
}

TEST_CASE("explored candidates are deterministic whatever the threads, and the unfolded one is the generated mapping",
          "[explore][runner]") {
    const Setup s = default_job();
    const VariantSpec& prediction = s.experiment.variants[1];
    REQUIRE(prediction.variant == Variant::prediction);
    // The candidates laid from the host's processor (start 0): 24 of them.
    std::vector<Candidate> from_host;
    for (const auto& c : design_space(Variant::prediction, 6, 18))
        if (c.start == 0) from_host.push_back(c);
    const auto one = evaluate({s.experiment, prediction, s.robot, s.hardware, 20, Feeding::free_running, 1}, from_host);
    const auto two = evaluate({s.experiment, prediction, s.robot, s.hardware, 20, Feeding::free_running, 2}, from_host);
    REQUIRE(one.size() == 24);
    REQUIRE(two.size() == one.size());
    std::size_t ran = 0;
    for (std::size_t k = 0; k < one.size(); ++k) {
        REQUIRE(one[k].run.has_value() == two[k].run.has_value());
        if (!one[k].run) continue;
        ++ran;
        CHECK(one[k].run->period == two[k].run->period);
        CHECK(one[k].run->latency == two[k].run->latency);
    }
    CHECK(ran >= 12);  // the 12 double-buffered candidates ran when this was written; fewer is a regression
    // Candidate 22: 12 processors, single-buffered: the generated mapping with its C004s "auto".
    const VariantRun generated = run_variant(s.experiment, prediction, s.robot, s.hardware, 20, Feeding::free_running);
    CHECK(one[22].candidate.processors == 12);
    CHECK(one[22].candidate.buffering == Buffering::single);
    REQUIRE(one[22].run);
    CHECK(one[22].run->period == generated.period);
    CHECK(one[22].run->processors == 12);
    CHECK(one[22].run->c004_connections == generated.c004_connections);

    // The front: no point of it is dominated, and every other point is dominated by one of it.
    const auto front = pareto_front(one);
    REQUIRE(!front.empty());
    const auto dominates = [&](std::size_t a, std::size_t b) {
        const VariantRun& ra = *one[a].run;
        const VariantRun& rb = *one[b].run;
        return ra.processors <= rb.processors && ra.period <= rb.period &&
               (ra.processors < rb.processors || ra.period < rb.period);
    };
    for (std::size_t k = 0; k < one.size(); ++k) {
        if (!one[k].run) {
            CHECK(std::find(front.begin(), front.end(), k) == front.end());
            continue;
        }
        const bool on_front = std::find(front.begin(), front.end(), k) != front.end();
        bool dominated = false, covered = false;
        for (std::size_t j = 0; j < one.size(); ++j) dominated = dominated || (one[j].run && dominates(j, k));
        for (const std::size_t f : front)
            covered = covered || dominates(f, k) ||
                      (f != k && one[f].run->processors == one[k].run->processors && one[f].run->period == one[k].run->period);
        if (on_front) CHECK(!dominated);
        else CHECK(covered);
    }
}
