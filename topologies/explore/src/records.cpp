#include "tsim/explore/records.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tsim/formats/input_error.hpp"

namespace tsim::explore {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* records_stem = "explore-records";

// The records' format. A run's record holds its CPU utilisations, which a climb starting from a
// recorded candidate needs to look at the busiest processor's neighbours first (climb.cpp,
// busiest_first); a file of format 1 holds none, so a climb from it could not go the way of an
// uninterrupted search's: it is refused.
constexpr int records_format = 2;

std::string file_name(sweep::Shard shard) {
    return shard.whole() ? fmt::format("{}.jsonl", records_stem) : fmt::format("{}.shard-{}-of-{}.jsonl", records_stem, shard.k, shard.n);
}

Json settings_json(const RecordSettings& s, sweep::Shard shard) {
    return {{"tsim_explore_records", records_format}, {"experiment", s.experiment}, {"fingerprint", fmt::format("{:016x}", s.fingerprint)},
            {"variant", s.variant}, {"objective", s.objective}, {"feeding", s.feeding}, {"budget", s.budget},
            {"seed", s.seed}, {"samples", s.samples}, {"shard", fmt::format("{}/{}", shard.k, shard.n)}};
}

// The settings line of a file against this run's: the first that differs, as the option to change.
void check_settings(const std::string& path, const Json& line, const RecordSettings& s, sweep::Shard shard) {
    const Json want = settings_json(s, shard);
    const auto option = [](const std::string& key) {
        return key == "experiment" ? std::string("EXPERIMENT") : key == "fingerprint" ? std::string("the experiment (after --set) or a file it names") : "--" + key;
    };
    const auto format = line.find("tsim_explore_records");
    if (format != line.end() && *format != want["tsim_explore_records"])
        throw formats::InputError(path, "line 1", fmt::format("records of format {}, this tsim reads format {} only (they lack the CPU "
                                                              "utilisations the climb needs): use another --out folder, or delete the file",
                                                              format->dump(), records_format));
    for (const auto& [key, value] : want.items()) {
        if (key == "shard") continue;  // any shard's results are this search's
        if (!line.contains(key)) throw formats::InputError(path, "line 1", fmt::format("not a tsim explore records file (no \"{}\")", key));
        if (line[key] != value)
            throw formats::InputError(path, "line 1", fmt::format("recorded with {} {}, this run has {}: rerun with the same settings, or use "
                                                         "another --out folder", option(key), line[key].dump(), value.dump()));
    }
}

Json record_json(std::size_t index, const Evaluated& e) {
    Json j = {{"index", index}, {"processors", e.candidate.processors}, {"start", e.candidate.start},
              {"buffering", std::string(to_string(e.candidate.buffering))},
              {"priority", std::string(to_string(e.candidate.priority))}, {"boards", e.candidate.boards},
              {"order", std::string(to_string(e.candidate.order))}, {"layout", std::string(to_string(e.candidate.layout))},
              {"forward", e.candidate.forward}, {"wrap", e.candidate.wrap}};
    if (!e.run) {
        j["deadlock"] = true;
        return j;
    }
    // What the explore output and the search use of a run (cmd_explore.cpp, search.cpp), times as
    // integer picoseconds so that they read back exactly.
    const runner::VariantRun& r = *e.run;
    j["run"] = {{"processors", r.processors}, {"period_ps", r.period.count()}, {"latency_ps", r.latency.count()},
                {"formula_ps", r.formula.count()}, {"bound_ps", r.bound.count()}, {"c004_connections", r.c004_connections}};
    // The CPUs' utilisations in the run's order, for the climb (busiest_first); nlohmann writes a
    // double as a text that reads back to the same double, so a climb from a record orders its
    // neighbours exactly as one from the run (a utilisation that is not a number, of an empty
    // window, as null).
    Json cpus = Json::array();
    for (const auto& u : r.cpus)
        cpus.push_back({{"name", u.name}, {"utilisation", std::isfinite(u.utilisation) ? Json(u.utilisation) : Json(nullptr)}});
    j["run"]["cpus"] = std::move(cpus);
    return j;
}

Evaluated record_of(const std::string& path, std::size_t line_number, const Json& j, const std::vector<Candidate>& space,
                    std::size_t& index) {
    const std::string where = fmt::format("line {}", line_number);
    try {
        index = j.at("index").get<std::size_t>();
        if (index >= space.size()) throw formats::InputError(path, where, fmt::format("candidate {} is not in the design space of {}", index, space.size()));
        const Candidate& c = space[index];
        if (j.at("processors").get<std::size_t>() != c.processors || j.at("start").get<std::size_t>() != c.start ||
            j.at("buffering").get<std::string>() != to_string(c.buffering) ||
            j.at("priority").get<std::string>() != to_string(c.priority) || j.at("boards").get<std::size_t>() != c.boards ||
            j.at("order").get<std::string>() != to_string(c.order) || j.at("layout").get<std::string>() != to_string(c.layout) ||
            j.at("forward").get<std::size_t>() != c.forward || j.at("wrap").get<std::size_t>() != c.wrap)
            throw formats::InputError(path, where, fmt::format("candidate {} is not the design space's candidate {} (another version of tsim?)", index, index));
        Evaluated e{c, std::nullopt};
        if (j.value("deadlock", false)) return e;
        const Json& r = j.at("run");
        runner::VariantRun run;
        run.buffering = c.buffering;
        run.processors = r.at("processors").get<std::size_t>();
        run.period = kernel::Picoseconds(r.at("period_ps").get<std::int64_t>());
        run.latency = kernel::Picoseconds(r.at("latency_ps").get<std::int64_t>());
        run.formula = kernel::Picoseconds(r.at("formula_ps").get<std::int64_t>());
        run.bound = kernel::Picoseconds(r.at("bound_ps").get<std::int64_t>());
        run.c004_connections = r.at("c004_connections").get<std::vector<std::string>>();
        for (const Json& u : r.at("cpus"))
            run.cpus.push_back({u.at("name").get<std::string>(), u.at("utilisation").is_null() ? std::numeric_limits<double>::quiet_NaN()
                                                                                              : u.at("utilisation").get<double>()});
        e.run = std::move(run);
        return e;
    } catch (const nlohmann::json::exception& x) {
        throw formats::InputError(path, where, fmt::format("not a candidate record: {}", x.what()));
    }
}

void write_all(int fd, const std::string& path, const std::string& text) {
    for (std::size_t written = 0; written < text.size();) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw formats::InputError(path, "", std::string("cannot append to the records: ") + std::strerror(errno));
        written += static_cast<std::size_t>(n);
    }
}

}  // namespace

CandidateRecords::CandidateRecords(std::string dir, RecordSettings settings, sweep::Shard shard, const std::vector<Candidate>& space)
    : dir_(std::move(dir)), settings_(std::move(settings)), shard_(shard), space_(space),
      own_((fs::path(dir_) / file_name(shard)).string()) {
    read_file(own_, true);
    reload();
}

CandidateRecords::~CandidateRecords() {
    if (fd_ >= 0) ::close(fd_);
}

void CandidateRecords::reload() {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir_, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(records_stem, 0) == 0 && entry.path().extension() == ".jsonl" && name != file_name(shard_))
            files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());  // the same order on every file system
    for (const auto& f : files) read_file(f, false);
}

// Complete lines only: a last line without its line break is a write cut short (ours: dropped
// before appending; another shard's: perhaps still being written).
void CandidateRecords::read_file(const std::string& path, bool own) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;
    std::string line;
    std::size_t number = 0;
    std::uint64_t complete = 0;
    while (std::getline(in, line)) {
        if (in.eof()) {  // no '\n' after it
            if (own) own_partial_ = true;
            break;
        }
        ++number;
        Json j;
        try {
            j = Json::parse(line);
        } catch (const nlohmann::json::exception&) {
            throw formats::InputError(path, fmt::format("line {}", number), "not JSON: not a tsim explore records file, or damaged");
        }
        if (number == 1) {
            check_settings(path, j, settings_, shard_);
        } else {
            std::size_t index = 0;
            Evaluated e = record_of(path, number, j, space_, index);
            known_.emplace(index, std::move(e));
        }
        complete += line.size() + 1;
    }
    if (own) {
        own_exists_ = number > 0;
        own_complete_bytes_ = complete;
    }
}

const Evaluated* CandidateRecords::find(std::size_t index) const {
    const auto it = known_.find(index);
    return it == known_.end() ? nullptr : &it->second;
}

void CandidateRecords::append(const std::vector<std::pair<std::size_t, Evaluated>>& results) {
    std::string text;
    for (const auto& [index, e] : results) text += record_json(index, e).dump() + "\n";
    if (!own_exists_) {  // the settings line and the first batch, whole, through a rename
        const std::string temporary = own_ + ".tmp." + std::to_string(::getpid());  // never another process's
        {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out << settings_json(settings_, shard_).dump() << "\n" << text;
            if (!out.flush()) throw formats::InputError(own_, "", "cannot write the records");
        }
        std::error_code ec;
        fs::rename(temporary, own_, ec);
        if (ec) throw formats::InputError(own_, "", "cannot write the records: " + ec.message());
        own_exists_ = true;
    } else {
        if (fd_ < 0) {
            if (own_partial_) fs::resize_file(own_, own_complete_bytes_);
            fd_ = ::open(own_.c_str(), O_WRONLY | O_APPEND);
            if (fd_ < 0) throw formats::InputError(own_, "", std::string("cannot append to the records: ") + std::strerror(errno));
        }
        write_all(fd_, own_, text);
    }
    for (const auto& [index, e] : results) known_.emplace(index, e);
}

RoundEvaluator records_evaluator(CandidateRecords& records, sweep::Shard shard, std::size_t batch, std::size_t& simulated) {
    return [&records, shard, batch = std::max<std::size_t>(1, batch), &simulated](
               const EvaluationSetting& setting, const std::vector<Candidate>& space,
               const std::vector<std::size_t>& round) -> std::optional<std::vector<Evaluated>> {
        std::vector<std::size_t> mine;
        for (const std::size_t k : round)
            if (!records.find(k) && shard.covers(k)) mine.push_back(k);
        for (std::size_t from = 0; from < mine.size(); from += batch) {
            const std::size_t to = std::min(mine.size(), from + batch);
            std::vector<Candidate> candidates;
            for (std::size_t i = from; i < to; ++i) candidates.push_back(space[mine[i]]);
            auto results = evaluate(setting, candidates);
            std::vector<std::pair<std::size_t, Evaluated>> batch_results;
            for (std::size_t i = from; i < to; ++i) batch_results.emplace_back(mine[i], std::move(results[i - from]));
            records.append(batch_results);
            simulated += to - from;
        }
        const auto missing = [&] {
            return std::any_of(round.begin(), round.end(), [&](std::size_t k) { return records.find(k) == nullptr; });
        };
        if (missing()) records.reload();
        if (missing()) return std::nullopt;
        std::vector<Evaluated> out;
        for (const std::size_t k : round) out.push_back(*records.find(k));
        return out;
    };
}

}  // namespace tsim::explore
