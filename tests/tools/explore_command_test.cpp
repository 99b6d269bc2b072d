// tsim explore end to end: the same output whatever --jobs (the heuristic's rounds depend only on
// earlier results), and the best written with --out, run by `tsim run`, gives exactly the period
// explore reported (both are simulated; nothing is copied from one to the other but the files),
// also for a best on fewer boards than the platform's, with tasks at high priority, and of the
// split and wrapped layouts; a best that deadlocks fed the other way is flagged.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/scratch_dir.hpp"
#include "support/tsim_process.hpp"

namespace {

using nlohmann::json;
using tsim::test::ScratchDir;

const std::string experiment = std::string(TSIM_SOURCE_DIR) + "/configs/experiments/fast9_puma560.json";

std::string run_ok(const ScratchDir& s, const std::vector<std::string>& args) { return tsim::test::run_tsim_ok(args, s.dir); }

}  // namespace

TEST_CASE("explore prints byte-identical output with --jobs 1 and --jobs 2, beyond the budget too", "[explore][tools]") {
    const ScratchDir s("explore_jobs");
    for (const std::string format : {"table", "json"}) {
        const std::vector<std::string> args{"explore", experiment, "--budget", "9", "--seed", "3", "--climb", "150", "--format", format};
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
                                                  "--climb", "80", "--jobs", "2", "--out", dir, "--format", "json"}));
        REQUIRE(found["best"]["experiment"] == dir + "/experiment.json");
        CHECK(found["best"]["layout"] == "climbed");
        REQUIRE(found["best"]["other_feeding_deadlocks"] == false);  // else tsim run exits 3 (the case below)
        const json ran = json::parse(run_ok(s, {"run", dir + "/experiment.json", "--format", "json"}));
        REQUIRE(ran["variants"].size() == 1);
        const json& report = feeding == "host_fed" ? ran["variants"][0] : ran["variants"][0]["free_running"];
        INFO(feeding);
        CHECK(report["period_s"] == found["best"]["period_s"]);
        CHECK(report["latency_s"] == found["best"]["latency_s"]);
        CHECK(ran["variants"][0]["processors"] == found["best"]["processors"]);
    }
}

TEST_CASE("a best that deadlocks fed the other way is flagged, and tsim run on it exits 3 naming that feeding", "[explore][tools]") {
    // The prediction version host fed, 6 candidates and a climb of 100 runs: the climb reaches a
    // single-buffered placement whose routed messages share links; at the free-running pace they
    // block each other (explore cannot know without running it: tsim run runs both feedings).
    const ScratchDir s("explore_other_feeding");
    const std::string dir = s / "best";
    const auto o = tsim::test::run_tsim({"explore", experiment, "--feeding", "host_fed", "--budget", "6", "--climb", "100", "--jobs", "2",
                                         "--out", dir, "--format", "json"},
                                        s.dir);
    INFO(o.stderr_text);
    REQUIRE(o.code == 0);
    const json found = json::parse(o.stdout_text);
    CHECK(found["best"]["buffering"] == "single");
    CHECK(found["best"]["other_feeding_deadlocks"] == true);
    CHECK(o.stderr_text == "tsim explore: warning: the best deadlocks free running, so tsim run " + dir +
                               "/experiment.json exits 3 on it (it runs both feedings); double buffering or another placement may avoid that\n");
    const auto ran = tsim::test::run_tsim({"run", dir + "/experiment.json"}, s.dir);
    INFO(ran.stderr_text);
    CHECK(ran.code == 3);
    CHECK(ran.stderr_text.find("the prediction variant (free_running) deadlocked") != std::string::npos);
    CHECK(ran.stdout_text.empty());
}

TEST_CASE("a best on fewer boards, or with tasks at high priority, runs under tsim run with exactly the period explore found",
          "[explore][tools]") {
    const ScratchDir s("explore_boards");
    // The modified version on two Fast9s: its own layout (6 processors from a.T0) fits on board a,
    // so with a budget of those 8 candidates (2 buffering x (3 priorities + B first)) the best is on board a
    // alone, the platform cut to it.
    const std::string configs = std::string(TSIM_SOURCE_DIR) + "/configs";
    json x = json::parse(std::ifstream(experiment));
    x["robot"] = configs + "/robots/puma560.json";
    x["trajectory"] = configs + "/robots/trajectories/puma560_sinusoid.json";
    x["platform"] = configs + "/boards/fast9x2.json";
    x["variants"] = json::array({"modified"});
    const std::string file = s / "modified_on_two.json";
    std::ofstream(file) << x.dump();
    // The sequential version (every task on one T805) of the default job: its own layout's
    // 8 candidates. Host fed, its F tasks at high priority give the shortest period (2480.90 us
    // against 2481.28 with none); free running the periods tie (2387.30 us, the first candidate,
    // none at high priority, wins), and its B tasks at high priority give the shortest latency
    // (6636.68 us against 7090.98: each B_i runs as soon as its inputs are there), so that search
    // minimises the latency. The REQUIRE below keeps the test about priorities if that changes.
    for (const auto& [explored, variant, feeding, objective] :
         {std::tuple{file, "modified", "free_running", "period"}, std::tuple{file, "modified", "host_fed", "period"},
          std::tuple{experiment, "sequential", "free_running", "latency"}, std::tuple{experiment, "sequential", "host_fed", "period"}}) {
        const std::string dir = s / (std::string(variant) + "_" + feeding);
        const json found = json::parse(run_ok(s, {"explore", explored, "--variant", variant, "--feeding", feeding, "--objective", objective,
                                                  "--budget", "8", "--climb", "0", "--out", dir, "--format", "json"}));
        INFO(variant << " " << feeding << " " << objective);
        CHECK(found["best"]["boards"] == json::array({"a"}));
        if (std::string(variant) == "sequential") REQUIRE(found["best"]["high_priority"] != "none");
        const json platform = json::parse(std::ifstream(dir + "/platform.json"));
        CHECK(platform["boards"].size() == 1);
        CHECK(platform.value("cables", json::array()).empty());
        const json mapping = json::parse(std::ifstream(dir + "/mapping.json"));
        std::size_t high = 0;
        for (const auto& t : mapping["tasks"]) high += t.value("priority", "low") == "high" ? 1 : 0;
        CHECK((high == 0) == (found["best"]["high_priority"] == "none"));
        const json ran = json::parse(run_ok(s, {"run", dir + "/experiment.json", "--format", "json"}));
        REQUIRE(ran["variants"].size() == 1);
        const json& report = std::string(feeding) == "host_fed" ? ran["variants"][0] : ran["variants"][0]["free_running"];
        CHECK(report["period_s"] == found["best"]["period_s"]);
        CHECK(report["latency_s"] == found["best"]["latency_s"]);
    }
}

TEST_CASE("a best on a generated network of boards runs under tsim run with exactly the period explore found",
          "[explore][tools]") {
    const ScratchDir s("explore_generated_boards");
    // The default job's prediction version on fast9x3, a pipeline of three Fast9s generated from
    // the board ("generate" with "board"): the best uses boards a and b with C004 connections made
    // for it, which the written platform (listed boards, the cable between them, the crossbar
    // settings) must keep, so that tsim run routes as the candidate ran.
    const std::string dir = s / "best";
    const json found = json::parse(run_ok(s, {"explore", experiment, "--set", "variants.1.platform=fast9x3", "--budget", "5",
                                              "--samples", "6", "--jobs", "1", "--out", dir, "--format", "json"}));
    const json platform = json::parse(std::ifstream(dir + "/platform.json"));
    CHECK_FALSE(platform.contains("generate"));
    CHECK(platform["boards"].size() == found["best"]["boards"].size());
    CHECK(platform["c004"].is_array());
    CHECK_FALSE(found["best"]["c004_connections"].empty());
    const json ran = json::parse(run_ok(s, {"run", dir + "/experiment.json", "--samples", "6", "--format", "json"}));
    REQUIRE(ran["variants"].size() == 1);
    CHECK(ran["variants"][0]["free_running"]["period_s"] == found["best"]["period_s"]);
    CHECK(ran["variants"][0]["free_running"]["latency_s"] == found["best"]["latency_s"]);
}

TEST_CASE("a split or wrapped best runs under tsim run with exactly the period explore found, its tasks where the layout puts them",
          "[explore][tools]") {
    const ScratchDir s("explore_layouts");
    // When this was written: on one Fast9 the local search of 60 finds the split 6+3 from a.T0
    // best (416.13 us against 424.94 folded); on two, that of 48 the wrapped j = 4 from a.T0
    // (297.17 against 309.03). The REQUIREs keep the test about those layouts if that changes.
    // Where each task must be: F_1..F_6 on a.T0..a.T5, then B_6 B_5 | B_4 B_3 | B_2 B_1 on
    // a.T6, a.T7, a.T8 (split_offsets); B_1..B_4 on a.T0..a.T3, F_1..F_6 on a.T4..a.T8 and b.T0,
    // B_6 B_5 on b.T1, b.T2 (wrapped_offsets), along the pipeline order a.T0 .. a.T8, b.T0 ...
    const std::map<std::string, std::string> split{{"F1", "a.T0"}, {"F2", "a.T1"}, {"F3", "a.T2"}, {"F4", "a.T3"},
                                                   {"F5", "a.T4"}, {"F6", "a.T5"}, {"B6", "a.T6"}, {"B5", "a.T6"},
                                                   {"B4", "a.T7"}, {"B3", "a.T7"}, {"B2", "a.T8"}, {"B1", "a.T8"}};
    const std::map<std::string, std::string> wrapped{{"B1", "a.T0"}, {"B2", "a.T1"}, {"B3", "a.T2"}, {"B4", "a.T3"},
                                                     {"F1", "a.T4"}, {"F2", "a.T5"}, {"F3", "a.T6"}, {"F4", "a.T7"},
                                                     {"F5", "a.T8"}, {"F6", "b.T0"}, {"B6", "b.T1"}, {"B5", "b.T2"}};
    for (const auto& [platform, budget, layout, where] : {std::tuple{"../boards/fast9x1.json", "60", "split", split},
                                                          std::tuple{"../boards/fast9x2.json", "48", "wrapped", wrapped}}) {
        const std::string dir = s / layout;
        const json found = json::parse(run_ok(s, {"explore", experiment, "--set", std::string("variants.1.platform=") + platform,
                                                  "--budget", budget, "--climb", "0", "--jobs", "2", "--out", dir, "--format", "json"}));
        INFO(layout);
        REQUIRE(found["best"]["layout"] == layout);
        CHECK(found["best"]["start"] == "a.T0");
        std::map<std::string, std::string> on;
        const json mapping = json::parse(std::ifstream(dir + "/mapping.json"));
        for (const auto& t : mapping["tasks"])
            on[t["task"].get<std::string>()] = t["processor"].get<std::string>();
        CHECK(on == where);
        const json ran = json::parse(run_ok(s, {"run", dir + "/experiment.json", "--format", "json"}));
        REQUIRE(ran["variants"].size() == 1);
        CHECK(ran["variants"][0]["free_running"]["period_s"] == found["best"]["period_s"]);
        CHECK(ran["variants"][0]["free_running"]["latency_s"] == found["best"]["latency_s"]);
        CHECK(ran["variants"][0]["processors"] == found["best"]["processors"]);
    }
}
