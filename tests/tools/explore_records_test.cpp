// tsim explore --out DIR keeps each candidate simulated in DIR's records: an interrupted search
// resumes from them with byte-identical output and records, recorded candidates are taken from the
// records rather than simulated, a folder written with other settings or holding a record of
// another candidate (its layout) is refused, and shards sharing a folder give exactly the
// unsharded result (exhaustive and local search).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/scratch_dir.hpp"
#include "support/tsim_process.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using tsim::test::ScratchDir;
using tsim::test::read_file;

const std::string experiment = std::string(TSIM_SOURCE_DIR) + "/configs/experiments/fast9_puma560.json";

std::string run_ok(const ScratchDir& s, const std::vector<std::string>& args) { return tsim::test::run_tsim_ok(args, s.dir); }

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
    return text;
}

std::set<std::size_t> indices(const std::string& records) {
    std::set<std::size_t> out;
    const auto lines = lines_of(records);
    for (std::size_t k = 1; k < lines.size(); ++k) out.insert(json::parse(lines[k])["index"].get<std::size_t>());
    return out;
}

// The heuristic (12 of the 2092 candidates of the prediction version on two boards), and a short climb.
const std::vector<std::string> heuristic_args = {"explore", experiment, "--budget", "12", "--seed", "5", "--climb", "100", "--jobs", "2"};
// The exhaustive search of the modified version on one board (312 candidates: placements, buffering, shared priorities and order),
// without a climb (its placements are not recorded: the best is the records').
const std::vector<std::string> exhaustive_args = {"explore", experiment, "--variant", "modified", "--budget", "320", "--climb", "0", "--jobs", "2"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

}  // namespace

TEST_CASE("an interrupted explore resumes from its records with byte-identical output and records", "[explore][tools]") {
    const ScratchDir s("explore_resume");
    const std::string dir = s / "out";
    const std::string first = run_ok(s, with(heuristic_args, {"--out", dir}));
    const std::string records = read_file(dir + "/explore-records.jsonl");
    const auto lines = lines_of(records);
    REQUIRE(lines.size() == 13);  // the settings and the 12 candidates
    // A kill after 4 candidates, in the middle of the 5th record's write.
    fs::remove_all(dir);
    fs::create_directory(dir);
    std::string cut = lines[0] + "\n";
    for (std::size_t k = 1; k <= 4; ++k) cut += lines[k] + "\n";
    cut += lines[5].substr(0, lines[5].size() / 2);
    write_text(dir + "/explore-records.jsonl", cut);
    CHECK(run_ok(s, with(heuristic_args, {"--out", dir})) == first);
    CHECK(read_file(dir + "/explore-records.jsonl") == records);
    // Once more, with every candidate recorded: nothing changes.
    CHECK(run_ok(s, with(heuristic_args, {"--out", dir})) == first);
    CHECK(read_file(dir + "/explore-records.jsonl") == records);
}

TEST_CASE("a resumed explore takes recorded candidates from the records instead of simulating them", "[explore][tools][slow]") {
    const ScratchDir s("explore_recorded");
    const std::string dir = s / "out";
    const json found = json::parse(run_ok(s, with(exhaustive_args, {"--out", dir, "--format", "json"})));
    const std::string path = dir + "/explore-records.jsonl";
    auto lines = lines_of(read_file(path));
    // Every recorded period 1 us shorter: a rerun that reads the records reports the shorter ones
    // (a rerun that simulated would report the simulated ones); the order of the periods, and so
    // the front and the best, stay as they were.
    std::string text = lines[0] + "\n";
    for (std::size_t k = 1; k < lines.size(); ++k) {
        json r = json::parse(lines[k]);
        if (r.contains("run")) r["run"]["period_ps"] = r["run"]["period_ps"].get<std::int64_t>() - 1000000;
        text += r.dump() + "\n";
    }
    write_text(path, text);
    const json again = json::parse(run_ok(s, with(exhaustive_args, {"--out", dir, "--format", "json"})));
    // 1e-12 s: the rounding of a period of about 1e-3 s written as a double.
    CHECK(again["best"]["period_s"].get<double>() == Approx(found["best"]["period_s"].get<double>() - 1e-6).margin(1e-12));
    REQUIRE(again["candidates"].size() == found["candidates"].size());
    for (std::size_t k = 0; k < found["candidates"].size(); ++k)
        if (found["candidates"][k].contains("period_s"))
            CHECK(again["candidates"][k]["period_s"].get<double>() ==
                  Approx(found["candidates"][k]["period_s"].get<double>() - 1e-6).margin(1e-12));
}

TEST_CASE("explore refuses records written with other settings", "[explore][tools][errors]") {
    const ScratchDir s("explore_settings");
    const std::string dir = s / "out";
    run_ok(s, with(heuristic_args, {"--out", dir}));
    const std::string path = dir + "/explore-records.jsonl";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--budget", "13"}, "recorded with --budget 12, this run has 13"},
        {{"--seed", "6"}, "recorded with --seed 5, this run has 6"},
        {{"--feeding", "host_fed"}, "recorded with --feeding \"free_running\", this run has \"host_fed\""},
        {{"--objective", "latency"}, "recorded with --objective \"period\", this run has \"latency\""},
        {{"--samples", "10"}, "recorded with --samples 20, this run has 10"},
        {{"--set", "dt_s=0.002"}, "recorded with the experiment (after --set) or a file it names"},
    };
    for (const auto& [more, message] : cases) {
        auto args = with(heuristic_args, {"--out", dir});
        const auto given = std::find(args.begin(), args.end(), more[0]);
        if (given != args.end())
            *(given + 1) = more[1];  // --budget and --seed: the other value
        else
            args.insert(args.end(), more.begin(), more.end());
        const auto o = tsim::test::run_tsim(args, s.dir);
        INFO(o.stderr_text);
        CHECK(o.code == 2);
        CHECK(o.stderr_text.find("tsim: error: " + path + ": line 1: " + message) == 0);
        CHECK(std::count(o.stderr_text.begin(), o.stderr_text.end(), '\n') == 1);
        CHECK(o.stdout_text.empty());
    }
}

TEST_CASE("explore refuses records of the format without CPU utilisations", "[explore][tools][errors]") {
    // A climb from a recorded candidate orders its neighbours by the run's CPU utilisations, which
    // format 1 did not keep: such a file, its settings otherwise this run's, is refused at line 1.
    const ScratchDir s("explore_format");
    const std::string dir = s / "out";
    run_ok(s, with(heuristic_args, {"--out", dir}));
    const std::string path = dir + "/explore-records.jsonl";
    auto lines = lines_of(read_file(path));
    REQUIRE(lines[0].find("{\"tsim_explore_records\":2,") == 0);
    // Every CPU that ran a task or a routing process: at least the run's processors.
    REQUIRE(json::parse(lines[1])["run"]["cpus"].size() >= json::parse(lines[1])["run"]["processors"].get<std::size_t>());
    std::string text = replaced(lines[0], "\"tsim_explore_records\":2", "\"tsim_explore_records\":1") + "\n";
    for (std::size_t k = 1; k < lines.size(); ++k) {
        json r = json::parse(lines[k]);
        if (r.contains("run")) r["run"].erase("cpus");
        text += r.dump() + "\n";
    }
    write_text(path, text);
    const auto o = tsim::test::run_tsim(with(heuristic_args, {"--out", dir}), s.dir);
    INFO(o.stderr_text);
    CHECK(o.code == 2);
    CHECK(o.stderr_text.find("tsim: error: " + path + ": line 1: records of format 1, this tsim reads format 2 only") == 0);
    CHECK(std::count(o.stderr_text.begin(), o.stderr_text.end(), '\n') == 1);
    CHECK(o.stdout_text.empty());
}

TEST_CASE("explore refuses records made before a file the experiment names was edited", "[explore][tools][errors]") {
    // The experiment beside its own copy of the robot (the other files it names are built in).
    const ScratchDir s("explore_inputs");
    json document = json::parse(read_file(experiment));
    document["robot"] = "robot.json";
    write_text(s / "experiment.json", document.dump());
    const std::string robot = read_file(std::string(TSIM_SOURCE_DIR) + "/configs/robots/puma560.json");
    write_text(s / "robot.json", robot);
    const std::string dir = s / "out";
    const std::vector<std::string> args = {"explore", s / "experiment.json", "--budget", "6", "--climb", "0", "--out", dir};
    const std::string first = run_ok(s, args);
    CHECK(run_ok(s, args) == first);  // the same inputs: resumed
    write_text(s / "robot.json", replaced(robot, "\"mass\": 17.4", "\"mass\": 17.5"));
    const auto o = tsim::test::run_tsim(args, s.dir);
    INFO(o.stderr_text);
    CHECK(o.code == 2);
    CHECK(o.stderr_text.find("tsim: error: " + dir + "/explore-records.jsonl: line 1: recorded with the experiment (after --set) or a "
                             "file it names") == 0);
    CHECK(o.stdout_text.empty());
}

TEST_CASE("explore refuses a record whose layout is not that of the design space's candidate", "[explore][tools][errors]") {
    const ScratchDir s("explore_layout_record");
    const std::string dir = s / "out";
    run_ok(s, with(heuristic_args, {"--out", dir}));
    const std::string path = dir + "/explore-records.jsonl";
    const std::string good = read_file(path);
    REQUIRE(lines_of(good).size() == 13);
    const json second = json::parse(lines_of(good)[1]);
    REQUIRE(second["layout"] == "folded");
    // The second line (the first record) with another layout, P_F or j, or without the layout
    // (a records file of a version before the split family): refused at that line, exit 2.
    for (const auto& [from, to, message] :
         {std::tuple{std::string("\"layout\":\"folded\""), std::string("\"layout\":\"split\""), std::string("is not the design space's candidate")},
          std::tuple{std::string("\"forward\":0"), std::string("\"forward\":3"), std::string("is not the design space's candidate")},
          std::tuple{std::string("\"wrap\":0"), std::string("\"wrap\":2"), std::string("is not the design space's candidate")},
          std::tuple{std::string("\"layout\":\"folded\","), std::string(""), std::string("not a candidate record")}}) {
        auto lines = lines_of(good);
        REQUIRE(lines[1].find(from) != std::string::npos);
        lines[1] = replaced(lines[1], from, to);
        std::string text;
        for (const auto& l : lines) text += l + "\n";
        write_text(path, text);
        const auto o = tsim::test::run_tsim(with(heuristic_args, {"--out", dir}), s.dir);
        INFO(o.stderr_text);
        CHECK(o.code == 2);
        CHECK(o.stderr_text.find("tsim: error: " + path + ": line 2: ") == 0);
        CHECK(o.stderr_text.find(message) != std::string::npos);
    }
}

TEST_CASE("shards of an exhaustive explore split the space by index and merge into the unsharded result", "[explore][tools][slow]") {
    const ScratchDir s("explore_shards");
    const std::string whole = s / "whole", shared = s / "shared";
    const std::string expected = run_ok(s, with(exhaustive_args, {"--out", whole}));
    const std::string one = run_ok(s, with(exhaustive_args, {"--out", shared, "--shard", "1/2"}));
    CHECK(one.rfind("shard 1/2: simulated 156 candidates", 0) == 0);  // indices 0, 2, .., 310 of 312
    const std::string part1 = read_file(shared + "/explore-records.shard-1-of-2.jsonl");
    for (const std::size_t i : indices(part1)) CHECK(i % 2 == 0);
    CHECK(indices(part1).size() == 156);
    // The second shard finds the first's records in the folder: its round is complete.
    const std::string two = run_ok(s, with(exhaustive_args, {"--out", shared, "--shard", "2/2"}));
    CHECK(replaced(two, shared, whole) == expected);
    const std::string part2 = read_file(shared + "/explore-records.shard-2-of-2.jsonl");
    for (const std::size_t i : indices(part2)) CHECK(i % 2 == 1);
    CHECK(indices(part2).size() == 156);
    // The unsharded rerun on the shards' folder simulates nothing (it writes no record) and prints the same.
    CHECK(replaced(run_ok(s, with(exhaustive_args, {"--out", shared})), shared, whole) == expected);
    CHECK(!fs::exists(shared + "/explore-records.jsonl"));
}

TEST_CASE("shards of a local search rerun in turn reach exactly the unsharded result", "[explore][tools]") {
    const ScratchDir s("explore_shards_heuristic");
    const std::string whole = s / "whole", shared = s / "shared";
    const std::string expected = run_ok(s, with(heuristic_args, {"--out", whole}));
    std::string last;
    int passes = 0;
    for (; passes < 40; ++passes) {
        last = run_ok(s, with(heuristic_args, {"--out", shared, "--shard", std::to_string(passes % 3 + 1) + "/3"}));
        if (last.rfind("shard ", 0) != 0) break;
    }
    INFO("passes " << passes);
    CHECK(replaced(last, shared, whole) == expected);
    std::set<std::size_t> all;
    for (int k = 1; k <= 3; ++k) {
        const std::string path = shared + "/explore-records.shard-" + std::to_string(k) + "-of-3.jsonl";
        if (!fs::exists(path)) continue;
        for (const std::size_t i : indices(read_file(path))) {
            CHECK(i % 3 == static_cast<std::size_t>(k - 1));
            CHECK(all.insert(i).second);  // no candidate simulated twice
        }
    }
    CHECK(all.size() == 12);
}
