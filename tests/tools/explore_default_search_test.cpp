// The default search of `tsim explore` (the space's search within its budget, then the climbs of
// --climb's default; topologies/explore/README.md, "The climb") against a climb of 1600 runs from
// the same search, on the default job, in the two cases of the eight (the prediction and
// modified versions, host fed and free running, both algorithms; the README's table) that
// converge slowest: the longer climb goes the default's way and further, so it is never worse;
// where it is better it got there by more climbs (from other candidates), not further along the
// default's; and the prediction version host fed with lagrange, whose default climbs end at
// their optimum, is within 2% of it. The modified version host fed with newton_euler is where
// the 1000 runs end inside the third climb and the fourth finds 481.41 us against 534.29: a
// local search's gap to a longer one has no bound in general (the README's figures), so that
// case is checked for the why, not for a margin. Both figures are simulated; the reference is
// the longer search, not a figure written here.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/scratch_dir.hpp"
#include "support/tsim_process.hpp"

namespace {

using nlohmann::json;

const std::string experiment = std::string(TSIM_SOURCE_DIR) + "/configs/experiments/fast9_puma560.json";

json best_and_climb(const tsim::test::ScratchDir& s, std::vector<std::string> args) {
    args.insert(args.end(), {"--format", "json", "--jobs", "2"});
    return json::parse(tsim::test::run_tsim_ok(args, s.dir));
}

}  // namespace

TEST_CASE("a longer climb than the default is never worse, better only by more climbs, and within 2% where the default's climbs end",
          "[explore][tools][slow]") {
    const tsim::test::ScratchDir s("explore_default_search");
    // ends: the default's climbs end at the optimum the longer one reaches (measured, the README's table).
    for (const auto& [variant, feeding, algorithm, ends] : {std::tuple{"prediction", "host_fed", "lagrange", true},
                                                            std::tuple{"modified", "host_fed", "newton_euler", false}}) {
        const std::vector<std::string> args{"explore", experiment, "--variant", variant, "--feeding", feeding,
                                            "--set", std::string("algorithm=") + algorithm};
        auto longer = args;
        longer.insert(longer.end(), {"--climb", "1600"});
        const json found = best_and_climb(s, args);
        const json reference = best_and_climb(s, longer);
        const double period = found["best"]["period_s"].get<double>(), best = reference["best"]["period_s"].get<double>();
        INFO(variant << " " << feeding << " " << algorithm << ": default " << period << " s, --climb 1600 " << best << " s");
        CHECK(found["climb"]["evaluated"] == 1000);  // the default's runs all spent: a longer climb goes on
        CHECK(best <= period);
        if (best < period) CHECK(reference["climb"]["climbs"].get<std::size_t>() > found["climb"]["climbs"].get<std::size_t>());
        if (ends) CHECK(period <= 1.02 * best);
    }
}
