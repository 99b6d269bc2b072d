#pragma once
// What `tsim explore` prints of a search: the table (every candidate simulated with its period,
// latency, formula, ratio and lower bound, the Pareto front marked, then the best found, climbs
// included, and what the climbs did) and the JSON of the same (every field, times in seconds); a stopped shard's line. They
// write the search's and the climb's results and compute nothing of their own but the ratios.
#include <cstddef>
#include <optional>
#include <string>

#include "tsim/explore/climb.hpp"
#include "tsim/explore/records.hpp"
#include "tsim/explore/search.hpp"
#include "tsim/formats/experiment.hpp"

namespace tsim::explore {

struct ExploreReport {
    const formats::Experiment& experiment;
    const formats::VariantSpec& variant;
    std::string objective;   // as given: "period" or "latency" (limits.objective is its value)
    std::string feeding;     // as given: "host_fed" or "free_running"
    std::size_t climb_runs;  // --climb RUNS
    const SearchLimits& limits;
    const SearchResult& result;
    std::optional<ClimbResult> climbed;  // none with --climb 0
    formats::VariantSpec best;           // the best placement as it runs (best_variant)
    std::string written;                 // the best's experiment file, or "" without --out
    // Whether the best deadlocks fed the other way (other_feeding_deadlocks): `tsim run` runs every
    // variant both ways, so on the written experiment it then exits 3, and the output says so.
    bool other_feeding_deadlocks = false;
};

// The best (as best_variant gives it) simulated fed the other way from the search's `setting`:
// whether it deadlocks. A placement of single-buffered messages sharing links can deadlock at one
// pace and not at another (topologies/explore/README.md, "The best as files").
bool other_feeding_deadlocks(const EvaluationSetting& setting, const formats::VariantSpec& best);

// Whether the climb reached a placement better than the search's best (by limits.objective).
bool climb_improved(const SearchResult& result, const std::optional<ClimbResult>& climbed, Objective objective);
bool climb_improved(const ExploreReport& report);

// The best found, climbs included, as it runs: the climb's placement where it beats the search's
// best, otherwise the search's best candidate (candidate_variant).
formats::VariantSpec best_variant(const formats::VariantSpec& base, const SearchResult& result, const std::optional<ClimbResult>& climbed,
                                  Objective objective, std::size_t joints, formats::Algorithm algorithm);

std::string explore_table(const ExploreReport& report);
std::string explore_json(const ExploreReport& report);

// What a shard (`--shard k/n`, recording in `out`) that stopped for want of the other shards'
// results did: one line of JSON or of text.
std::string stopped_shard_json(const std::string& shard, const CandidateRecords& records, std::size_t simulated);
std::string stopped_shard_text(const std::string& shard, const std::string& out, const CandidateRecords& records,
                               std::size_t simulated);

}  // namespace tsim::explore
