#pragma once
// `tsim explore --out DIR` keeps every candidate it simulates as one line of a records file in
// DIR, so that an interrupted search resumes and shards can share their work (topologies/explore/README.md,
// "Resuming and sharding"). A records file is JSON lines:
//     {"tsim_explore_records":2,"experiment":"...","fingerprint":"...","variant":"prediction",...}
//     {"index":17,"processors":3,"start":0,"buffering":"double","priority":"none","boards":0,"order":"forward_first",
//      "layout":"folded","forward":0,"wrap":0,"run":{"processors":3,"period_ps":...,"cpus":[{"name":"a.T0","utilisation":0.93},...]}}
// The first line holds the settings the results depend on or that decide which candidates run
// (experiment and its fingerprint, variant, objective, feeding, budget, seed, samples); a file
// written with other settings is refused. Then one line per candidate simulated, by its index in
// the design space, with what the explore output and the climb use of its run (the CPUs'
// utilisations: climb.cpp's busiest_first) or "deadlock": true; a file of another format is
// refused. The file is made whole (settings line through a temporary file and a rename); records are appended
// with one write() each batch, so a kill leaves complete lines and at most one incomplete last
// line, which the next run drops. The unsharded run writes explore-records.jsonl, shard k/n
// explore-records.shard-k-of-n.jsonl; every run reads all of them, so a folder holding every
// shard's file gives the unsharded result without simulating again.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tsim/explore/search.hpp"
#include "tsim/sweep/shard.hpp"

namespace tsim::explore {

struct RecordSettings {
    std::string experiment;        // the EXPERIMENT argument as given
    std::uint64_t fingerprint = 0; // of the experiment document after --set and the files it names (cmd_explore.cpp)
    std::string variant;
    std::string objective;
    std::string feeding;
    std::size_t budget = 0;
    std::uint64_t seed = 0;
    std::size_t samples = 0;
};

class CandidateRecords {
public:
    // Reads every records file in `dir` (which must exist), each checked to have `settings` and
    // records of candidates of `space`; the file this run appends to is `shard`'s.
    CandidateRecords(std::string dir, RecordSettings settings, sweep::Shard shard, const std::vector<Candidate>& space);
    CandidateRecords(const CandidateRecords&) = delete;
    CandidateRecords& operator=(const CandidateRecords&) = delete;
    ~CandidateRecords();

    const Evaluated* find(std::size_t index) const;
    // Reads the other files again (other shards may have written more since).
    void reload();
    // Appends the results (space index, result) as one write, and keeps them.
    void append(const std::vector<std::pair<std::size_t, Evaluated>>& results);
    std::size_t size() const noexcept { return known_.size(); }
    const std::string& own_file() const noexcept { return own_; }

private:
    void read_file(const std::string& path, bool own);

    std::string dir_;
    RecordSettings settings_;
    sweep::Shard shard_;
    const std::vector<Candidate>& space_;
    std::string own_;
    std::map<std::size_t, Evaluated> known_;
    bool own_exists_ = false;
    std::uint64_t own_complete_bytes_ = 0;
    bool own_partial_ = false;
    int fd_ = -1;
};

// The round evaluator of a search with records (search.hpp): a round's candidates found in the
// records are taken from them; of the rest, those of `shard` (space index i with i % n == k - 1)
// are simulated `batch` at a time (at least one), each batch appended to the records; when the
// others' results are still missing after reading the folder again, the round cannot be completed
// here and the search stops. `simulated` counts the candidates simulated.
RoundEvaluator records_evaluator(CandidateRecords& records, sweep::Shard shard, std::size_t batch, std::size_t& simulated);

}  // namespace tsim::explore
