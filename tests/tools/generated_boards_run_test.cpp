// A generated pipeline of two Fast9 boards (tests/topologies/data/fast9x2_generated.json) in place
// of the hand-written fast9x2.json gives the default job byte for byte the same `tsim run` output:
// both are simulated; only the platform file differs.
#include <catch2/catch.hpp>

#include <string>

#include "support/scratch_dir.hpp"
#include "support/tsim_process.hpp"

TEST_CASE("tsim run gives the same output on a generated two-board pipeline as on fast9x2", "[platform][generate][tools]") {
    const tsim::test::ScratchDir s("generated_boards_run");
    const std::string root = TSIM_SOURCE_DIR;
    const std::string experiment = root + "/configs/experiments/fast9_puma560.json";
    const auto hand = tsim::test::run_tsim({"run", experiment}, s.dir);
    const auto generated = tsim::test::run_tsim(
        {"run", experiment, "--set", "variants.1.platform=" + root + "/tests/topologies/data/fast9x2_generated.json"}, s.dir);
    INFO(hand.stderr_text << generated.stderr_text);
    REQUIRE(hand.code == 0);
    REQUIRE(generated.code == 0);
    CHECK(hand.stdout_text.find("fast9x2") != std::string::npos);  // the prediction version ran on it
    CHECK(generated.stdout_text == hand.stdout_text);
}
