// tsim explore end to end: the same output whatever --jobs (the heuristic's rounds depend only on
// earlier results), and the best written with --out, run by `tsim run`, gives exactly the period
// explore reported (both are simulated; nothing is copied from one to the other but the files).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/scratch_dir.hpp"
#include "support/tsim_process.hpp"

namespace {

using nlohmann::json;
using tsim::test::ScratchDir;

const std::string experiment = std::string(TSIM_SOURCE_DIR) + "/configs/experiments/fast9_puma560.json";

std::string run_ok(const ScratchDir& s, const std::vector<std::string>& args) {
    const auto o = tsim::test::run_tsim(args, s.dir);
    INFO("stderr: " << o.stderr_text);
    REQUIRE(o.code == 0);
    return o.stdout_text;
}

}  // namespace

TEST_CASE("explore prints byte-identical output with --jobs 1 and --jobs 2, beyond the budget too", "[explore][tools]") {
    const ScratchDir s("explore_jobs");
    for (const std::string format : {"table", "json"}) {
        const std::vector<std::string> args{"explore", experiment, "--budget", "9", "--seed", "3", "--format", format};
        auto one = args, two = args;
        one.insert(one.end(), {"--jobs", "1"});
        two.insert(two.end(), {"--jobs", "2"});
        const std::string a = run_ok(s, one);
        CHECK(a == run_ok(s, two));
        CHECK(a.find("heuristic") != std::string::npos);
    }
}

TEST_CASE("the best explore writes with --out runs under tsim run with exactly the period explore found", "[explore][tools]") {
    const ScratchDir s("explore_out");
    for (const std::string feeding : {"free_running", "host_fed"}) {
        const std::string dir = s / ("best_" + feeding);
        const json found = json::parse(run_ok(s, {"explore", experiment, "--feeding", feeding, "--budget", "6",
                                                  "--jobs", "2", "--out", dir, "--format", "json"}));
        REQUIRE(found["best"]["experiment"] == dir + "/experiment.json");
        const json ran = json::parse(run_ok(s, {"run", dir + "/experiment.json", "--format", "json"}));
        REQUIRE(ran["variants"].size() == 1);
        const json& report = feeding == "host_fed" ? ran["variants"][0] : ran["variants"][0]["free_running"];
        INFO(feeding);
        CHECK(report["period_s"] == found["best"]["period_s"]);
        CHECK(report["latency_s"] == found["best"]["latency_s"]);
        CHECK(ran["variants"][0]["processors"] == found["best"]["processors"]);
    }
}
