// tsim sweep SWEEP.json --out results.csv [--jobs N] [--shard k/n]: runs every run of a sweep
// with the experiment runner and writes one tidy CSV row per run and variant (topologies/sweep/README.md).
//
// Writing (why it survives a kill): a new table is created whole (its identity file first, then the
// header and the first run's rows, each through a temporary file and a rename: a kill between the
// two leaves an identity without a table, which counts as no table); after that each run's rows
// are appended with one write() on a file opened O_APPEND, so a kill leaves complete runs and at
// worst one incomplete last line. Rerunning the command reads the table back, checks by its
// identity file that it is this sweep's (and shard's), drops an incomplete last line (truncating
// the file to its complete lines) and runs only the runs not in it. Bad input is found before the
// table is touched.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "output_file.hpp"
#include "progress_bar.hpp"
#include "tsim/sweep/sweep_metrics.hpp"
#include "tsim/runner/experiment_runner.hpp"
#include "tsim/runner/steady_state.hpp"
#include "tsim/sweep/sweep_engine.hpp"
#include "tsim/sweep/sweep_systems.hpp"

namespace tsim::tools {

namespace {

namespace fs = std::filesystem;
using namespace tsim::formats;
using namespace tsim::network;
using namespace tsim::runner;
using namespace tsim::sweep;

struct SweepCommandOptions {
    std::string sweep;
    std::string out;
    unsigned jobs = 1;
    std::string shard = "1/1";
    bool no_share = false;
};

// What an existing table holds.
struct ExistingTable {
    bool exists = false;
    std::vector<std::size_t> done;
    std::optional<std::string> header;
    std::uint64_t complete_bytes = 0;
    bool partial_tail = false;
};

ExistingTable read_existing(const std::string& path, const Sweep& sweep, Shard shard) {
    ExistingTable t;
    std::error_code ec;
    if (!fs::exists(path, ec)) return t;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the existing table for reading");
    TableReader reader(in, path, load_table_identity(path));
    check_identity(reader, sweep, shard);
    while (auto run = reader.next()) {
        check_run(reader, *run, sweep);
        t.done.push_back(run->index);
    }
    t.exists = true;
    t.header = reader.header();
    t.complete_bytes = reader.complete_bytes();
    t.partial_tail = reader.partial_tail() != 0;
    return t;
}

// The table on disk, growing by whole runs.
class AppendedTable {
public:
    AppendedTable(std::string path, std::string identity, ExistingTable existing)
        : path_(std::move(path)), identity_(std::move(identity)), existing_(std::move(existing)) {}
    AppendedTable(const AppendedTable&) = delete;
    AppendedTable& operator=(const AppendedTable&) = delete;
    ~AppendedTable() {
        if (fd_ >= 0) ::close(fd_);
    }

    void append(const std::string& text) {
        if (!existing_.exists) {
            write_output_file(identity_path(path_), identity_);
            write_output_file(path_, text);
            existing_.exists = true;
            return;
        }
        if (fd_ < 0) {
            if (existing_.partial_tail) fs::resize_file(path_, existing_.complete_bytes);
            fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND);
            if (fd_ < 0) throw InputError(path_, "", std::string("cannot append to the table: ") + std::strerror(errno));
        }
        for (std::size_t written = 0; written < text.size();) {
            const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) throw InputError(path_, "", std::string("cannot append to the table: ") + std::strerror(errno));
            written += static_cast<std::size_t>(n);
        }
    }
    bool exists() const noexcept { return existing_.exists; }

private:
    std::string path_;
    std::string identity_;  // the identity file's text
    ExistingTable existing_;
    int fd_ = -1;
};

// A sweep run as a message names it: its index and its parameters' values, as in the table's row.
std::string run_name(const Sweep& sweep, const SweepRun& r) {
    std::string parameters;
    for (std::size_t p = 0; p < sweep.parameters.size(); ++p)
        parameters += fmt::format("{}{}={}", p ? ", " : "", sweep.parameters[p].column, sweep.parameters[p].cell(r.value_of[p]));
    return fmt::format("{}: sweep run {} of {} ({})", sweep.file, r.index, sweep.runs, parameters);
}

// The warnings for the variants whose period is below their bound (tsim/runner/steady_state.hpp):
// told from the threads the runs run on, printed after the sweep in run-index order, so stderr
// is the same whatever --jobs.
class NotSteadyRuns {
public:
    explicit NotSteadyRuns(const Sweep& sweep) : sweep_(sweep) {}
    void add(const SweepRun& r, const VariantRun& v, bool baseline) {
        std::string line =
            fmt::format("tsim sweep: warning: {}: {} (\"samples\")", run_name(sweep_, r), not_steady_message(v, baseline));
        const std::lock_guard<std::mutex> lock(mutex_);
        lines_.emplace(r.index, std::move(line));  // a run's variants in their order
    }
    void print() const {
        for (const auto& [index, line] : lines_) std::fprintf(stderr, "%s\n", line.c_str());
    }

private:
    const Sweep& sweep_;
    std::mutex mutex_;
    std::multimap<std::size_t, std::string> lines_;
};

// The experiment runner, with a deadlock naming the sweep run it happened in. The engine writes
// the runs before it, so the table keeps them and a resumed sweep starts at this run.
RunFunction naming_deadlocked_run(const Sweep& sweep, std::shared_ptr<SharedSimulations> shared, NotSteadyRuns& not_steady) {
    auto sink = [&not_steady](const SweepRun& r, const VariantRun& v, bool baseline) { not_steady.add(r, v, baseline); };
    return [&sweep, run = experiment_run_function(std::move(shared), sink)](const SweepRun& r) {
        try {
            return run(r);
        } catch (const SimulatedDeadlock& d) {
            throw SimulatedDeadlock(fmt::format("{}: {}", run_name(sweep, r), d.what()));
        }
    };
}

// The summary's note on shared simulations (topologies/sweep/README.md, "Shared simulations").
std::string sharing_note(const SharedSimulations& shared, std::size_t ran) {
    const SweepSystems& systems = shared.systems();
    if (systems.sharing())
        return shared.simulations() < ran ? fmt::format("; {} simulations (the other runs differ from one of them only "
                                                        "in dt or the trajectory)",
                                                        shared.simulations())
                                          : "";
    if (systems.open_at_most() == 0) return "";  // nothing varies dt or the trajectory alone
    return fmt::format("; every run simulated: dt or the trajectory varies outside {} other combinations (more than "
                       "{} simulations would wait for their later runs; put dt and the trajectory on the last axes "
                       "to share them)",
                       systems.open_at_most(), SweepSystems::default_max_open);
}

int run_sweep_command(const SweepCommandOptions& o) {
    const Shard shard = parse_shard(o.shard);
    const Sweep sweep = load_sweep(o.sweep);
    const fs::path target(o.out);
    std::error_code ec;
    if (!fs::is_directory(target.has_parent_path() ? target.parent_path() : fs::path("."), ec))
        throw InputError(o.out, "", "cannot write output: folder does not exist");
    ExistingTable existing = read_existing(o.out, sweep, shard);
    const std::size_t resumed = existing.done.size();

    const std::vector<std::size_t> done = existing.done;
    TableWriter writer(existing.header, o.out);
    AppendedTable table(o.out, identity_text(table_identity(sweep, shard)), std::move(existing));
    ProgressBar progress(::isatty(STDERR_FILENO) != 0);
    SweepOptions options;
    options.jobs = o.jobs;
    options.shard = shard;
    options.done = done;
    options.progress = [&](std::size_t d, std::size_t total) { progress.update(d, total); };
    const auto shared = o.no_share ? nullptr : std::make_shared<SharedSimulations>(SweepSystems(sweep, shard, done));
    NotSteadyRuns not_steady(sweep);
    std::size_t ran = 0;
    try {
        ran = run_sweep(sweep, naming_deadlocked_run(sweep, shared, not_steady), options,
                        [&](std::string_view header, std::string_view rows) { table.append(writer.text_for(header, rows)); });
    } catch (const SimulatedDeadlock&) {
        not_steady.print();  // of the runs before the deadlocked one, whose rows the table keeps
        throw;
    }
    // A shard with no run gets its table all the same (for tsim merge): its identity file and an
    // empty table (the header comes from a run's report).
    if (!table.exists()) table.append("");
    progress.finish();
    not_steady.print();
    std::printf("%s\n", fmt::format("{}: {} runs written to {}{}{}", sweep.name, ran, o.out,
                                    resumed ? fmt::format(" ({} were there already)", resumed) : "",
                                    shared ? sharing_note(*shared, ran) : "")
                            .c_str());
    return exit_ok;
}

}  // namespace

void register_sweep(CLI::App& app, CommandRunner& runner) {
    auto options = std::make_shared<SweepCommandOptions>();
    auto* cmd = app.add_subcommand(
        "sweep",
        "Run every run of a sweep (a base experiment and the parameters to vary: \"vary\" their product,\n"
        "\"zip\" groups changed together, \"each\" one at a time after the base run) and write one CSV\n"
        "row per run and variant: the run index, the varied parameters (empty: the base experiment's\n"
        "value), then every metric of the run report (units in the column names). Rerunning\n"
        "resumes: runs already in the table are skipped. The table's bytes do not depend on --jobs.\n"
        "A run whose period is below its lower bound (too few samples for its steady state; its\n"
        "speedup's hidden sequential baseline too) is written as measured and warned of on stderr\n"
        "after the sweep. Parameters:\n" +
            describe_sweep_parameters() +
            "Example: tsim sweep configs/sweeps/link_speed_variant.json --out results.csv --jobs 2");
    cmd->add_option("sweep", options->sweep, "the sweep file")->required();
    cmd->add_option("--out", options->out, "the CSV table to write or resume")->required();
    cmd->add_option("--jobs", options->jobs, "runs simulated at once (threads)")
        ->check(CLI::Range(1u, 256u))
        ->capture_default_str();
    cmd->add_flag("--no-share", options->no_share,
                  "simulate every run: by default runs that differ only in dt or the trajectory share one "
                  "simulation (the model's times do not depend on the samples' values; each run's torques "
                  "are its own) and the table is the same bytes either way");
    cmd->add_option("--shard", options->shard, "k/n: run only the runs whose index i has i % n == k - 1")
        ->capture_default_str();
    cmd->callback([options, &runner] { runner = [options] { return run_sweep_command(*options); }; });
}

}  // namespace tsim::tools
