// tsim sweep and tsim merge end to end, with the real experiment runner on a small sweep: the
// table's bytes do not depend on --jobs, the merged shards are the single run's bytes, a table cut
// in the middle of a row resumes to the same bytes, every run gives its report's columns, and a
// deadlocking run exits 3 leaving the runs before it in the table.
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "support/scratch_dir.hpp"
#include "support/tsim_process.hpp"
#include "tsim/sweep/sweep_table.hpp"

namespace {

using tsim::test::read_file;

// Runs tsim with `args` in the scratch folder `s`; its exit code.
int run_tsim(const tsim::test::ScratchDir& s, const std::vector<std::string>& args) {
    return tsim::test::run_tsim(args, s.dir).code;
}

// 2 link speeds x 2 variants of the default experiment, few samples.
const std::string sweep_text = R"({"kind": "sweep", "experiment": ")" TSIM_SOURCE_DIR
                               R"(/configs/experiments/fast9_puma560.json", "set": {"samples": 6},
    "vary": {"link_speed_mbit_s": [10, 20], "variant": ["sequential", "modified"]}})";

}  // namespace

TEST_CASE("tsim sweep writes the same bytes whatever --jobs, and merged shards are those bytes") {
    const tsim::test::ScratchDir s("tsim-sweep-tool");
    { std::ofstream(s / "sweep.json") << sweep_text; }
    REQUIRE(run_tsim(s, {"sweep", s / "sweep.json", "--out", s / "one.csv", "--jobs", "1"}) == 0);
    REQUIRE(run_tsim(s, {"sweep", s / "sweep.json", "--out", s / "two.csv", "--jobs", "2"}) == 0);
    const std::string one = read_file(s / "one.csv");
    CHECK(read_file(s / "two.csv") == one);

    REQUIRE(run_tsim(s, {"sweep", s / "sweep.json", "--out", s / "a.csv", "--shard", "1/3"}) == 0);
    REQUIRE(run_tsim(s, {"sweep", s / "sweep.json", "--out", s / "b.csv", "--shard", "2/3"}) == 0);
    REQUIRE(run_tsim(s, {"sweep", s / "sweep.json", "--out", s / "c.csv", "--shard", "3/3"}) == 0);
    REQUIRE(run_tsim(s, {"merge", s / "c.csv", s / "a.csv", s / "b.csv", "--out", s / "merged.csv"}) == 0);
    CHECK(read_file(s / "merged.csv") == one);
    CHECK(read_file(s / "merged.csv.meta.json") == read_file(s / "one.csv.meta.json"));

    // Cut in the middle of run 2's row, as a kill while appending it would leave the table.
    const std::size_t cut = one.find("\n2,") + 5;
    { std::ofstream(s / "resumed.csv", std::ios::binary) << one.substr(0, cut); }
    { std::ofstream(s / "resumed.csv.meta.json", std::ios::binary) << read_file(s / "one.csv.meta.json"); }
    REQUIRE(run_tsim(s, {"sweep", s / "sweep.json", "--out", s / "resumed.csv", "--jobs", "2"}) == 0);
    CHECK(read_file(s / "resumed.csv") == one);

    // One row per run (one variant each), the report's columns after the parameters.
    std::istringstream in(one);
    std::string line;
    std::getline(in, line);  // the header: plain CSV, the identity is in the file beside it
    const auto header = tsim::sweep::split_csv_line(line);
    CHECK(std::vector<std::string>(header.begin(), header.begin() + 5) ==
          std::vector<std::string>{"run", "link_speed_mbit_s", "variant", "platform", "processors"});
    const auto period = std::find(header.begin(), header.end(), "period_s") - header.begin();
    REQUIRE(period < static_cast<long>(header.size()));
    std::size_t rows = 0;
    while (std::getline(in, line)) {
        const auto fields = tsim::sweep::split_csv_line(line);
        CHECK(fields.size() == header.size());
        CHECK(std::stod(fields[static_cast<std::size_t>(period)]) > 0);
        ++rows;
    }
    CHECK(rows == 4);
}

// The sweep above runs 6 samples: the sequential version on one T805 completes its samples in
// pairs (a short and a long interval), and its 6-sample window holds one interval, the short one,
// so its period is below its lower bound. That bound is its formula, N(t(F_i) + t(B_i)), the
// compute of one CPU running every task with no message between transputers
// (topologies/runner/README.md, "Lower bound"), so the table itself says which rows are below it.
// The modified runs' speedups are against a hidden sequential run, which is warned of in the same way.
TEST_CASE("tsim sweep warns of each run below its lower bound, hidden baselines included, in run order whatever --jobs, and exits 0") {
    const tsim::test::ScratchDir s("tsim-sweep-not-steady");
    { std::ofstream(s / "sweep.json") << sweep_text; }
    const auto one = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "one.csv", "--jobs", "1"}, s.dir);
    const auto two = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "two.csv", "--jobs", "2"}, s.dir);
    CHECK(one.code == 0);
    CHECK(two.code == 0);
    CHECK(two.stderr_text == one.stderr_text);

    std::istringstream in(read_file(s / "one.csv"));
    std::string line;
    std::getline(in, line);
    const auto header = tsim::sweep::split_csv_line(line);
    const auto column = [&](const std::string& name) {
        const auto c = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
        REQUIRE(c < header.size());
        return c;
    };
    const std::size_t variant = column("variant"), period = column("period_s"), formula = column("formula_s"),
                      speed = column("link_speed_mbit_s");
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) rows.push_back(tsim::sweep::split_csv_line(line));
    REQUIRE(rows.size() == 4);
    // Each stderr line names its run; a modified run's line is about its hidden sequential baseline,
    // the same system as the sequential run at its link speed, so it is warned exactly when that run is.
    const auto line_of = [&](const std::string& run) {
        std::istringstream lines(one.stderr_text);
        std::string l;
        while (std::getline(lines, l))
            if (l.find("sweep run " + run + " of 4 (") != std::string::npos) return l;
        return std::string();
    };
    std::map<std::string, bool> below_at_speed;
    for (const auto& fields : rows)
        if (fields[variant] == "sequential") below_at_speed[fields[speed]] = std::stod(fields[period]) < std::stod(fields[formula]);
    std::size_t warned = 0;
    for (const auto& fields : rows) {
        INFO("run " << fields[0]);
        const std::string l = line_of(fields[0]);
        const bool baseline = l.find("the speedup's baseline, sequential (host_fed): period ") != std::string::npos;
        if (fields[variant] == "sequential") {
            CHECK((!l.empty() && !baseline) == below_at_speed.at(fields[speed]));
        } else {
            CHECK((!l.empty() && baseline) == below_at_speed.at(fields[speed]));
        }
        warned += !l.empty();
    }
    CHECK(warned == 4);
    // One line per warned run, nothing else.
    CHECK(static_cast<std::size_t>(std::count(one.stderr_text.begin(), one.stderr_text.end(), '\n')) == warned);
    CHECK(one.stderr_text.rfind("tsim sweep: warning: ", 0) == 0);
    CHECK(one.stderr_text.find("sequential (host_fed): period ") != std::string::npos);
}

TEST_CASE("a deadlock in a sweep run exits 3 naming the run, and the runs before it stay in the table") {
    const tsim::test::ScratchDir s("tsim-sweep-deadlock");
    // The hand-written mapping of the bad-input corpus: double-buffered it runs, single-buffered
    // and free running it deadlocks at 926 us of simulated time
    // (tests/bad_input/experiment_deadlocking_mapping.json says why).
    { std::ofstream(s / "sweep.json") << R"({"kind": "sweep", "experiment": ")" TSIM_SOURCE_DIR
          R"(/tests/bad_input/experiment_deadlocking_mapping.json", "set": {"samples": 20},
          "vary": {"feeding": ["free_running"], "set:variants.0.mapping.buffering": ["double", "single"]}})"; }
    const auto first = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "table.csv"}, s.dir);
    CHECK(first.code == 3);
    CHECK(first.stderr_text.find("sweep run 1 of 2 (feeding=free_running, variants.0.mapping.buffering=single)") != std::string::npos);
    CHECK(std::count(first.stderr_text.begin(), first.stderr_text.end(), '\n') == 1);
    // Run 0's row is in the table (header, one row per variant: one).
    const std::string table = read_file(s / "table.csv");
    std::istringstream in(table);
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    REQUIRE(lines.size() == 2);
    CHECK(lines[1].starts_with("0,free_running,double,"));

    // Resuming skips run 0 (its row is not written again) and stops at run 1 once more.
    const auto resumed = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "table.csv"}, s.dir);
    CHECK(resumed.code == 3);
    CHECK(resumed.stderr_text.find("sweep run 1 of 2") != std::string::npos);
    CHECK(read_file(s / "table.csv") == table);
}

TEST_CASE("resuming a table whose columns another version wrote is bad input, and the table is left as it was") {
    const tsim::test::ScratchDir s("tsim-sweep-old-header");
    { std::ofstream(s / "sweep.json") << sweep_text; }
    REQUIRE(run_tsim(s, {"sweep", s / "sweep.json", "--out", s / "table.csv"}) == 0);
    // The table of an older report: run 0 only, and a column under its former name.
    std::string table = read_file(s / "table.csv");
    table = table.substr(0, table.find("\n1,") + 1);
    const std::size_t column = table.find(",samples,");
    REQUIRE(column != std::string::npos);
    table.replace(column, 9, ",simulated_samples,");
    { std::ofstream(s / "table.csv", std::ios::binary) << table; }
    const auto o = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "table.csv"}, s.dir);
    CHECK(o.code == 2);
    CHECK(o.stderr_text.find((s / "table.csv") + ": line 1: its columns are not those of this tsim's report") !=
          std::string::npos);
    CHECK(std::count(o.stderr_text.begin(), o.stderr_text.end(), '\n') == 1);
    CHECK(read_file(s / "table.csv") == table);
}

TEST_CASE("a table without its identity file is neither resumed nor merged, and is left as it was") {
    const tsim::test::ScratchDir s("tsim-sweep-no-identity");
    { std::ofstream(s / "sweep.json") << sweep_text; }
    { std::ofstream(s / "table.csv", std::ios::binary) << "run,link_speed_mbit_s\n"; }
    const std::string expected = (s / "table.csv") + ": (document): not a tsim sweep table: it has no identity file " + (s / "table.csv.meta.json");
    for (const auto& args : {std::vector<std::string>{"sweep", s / "sweep.json", "--out", s / "table.csv"},
                             std::vector<std::string>{"merge", s / "table.csv", "--out", s / "merged.csv"}}) {
        const auto o = tsim::test::run_tsim(args, s.dir);
        CHECK(o.code == 2);
        CHECK(o.stderr_text.find(expected) != std::string::npos);
    }
    CHECK(read_file(s / "table.csv") == "run,link_speed_mbit_s\n");
    // A malformed identity file is an error at its member.
    { std::ofstream(s / "table.csv.meta.json") << R"({"kind": "sweep_table", "runs": 4, "fingerprint": "12"})"; }
    const auto o = tsim::test::run_tsim({"sweep", s / "sweep.json", "--out", s / "table.csv"}, s.dir);
    CHECK(o.code == 2);
    CHECK(o.stderr_text.find((s / "table.csv.meta.json") + ": /fingerprint: expected 16 hexadecimal digits") != std::string::npos);
}
