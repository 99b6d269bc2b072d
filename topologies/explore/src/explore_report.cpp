#include "tsim/explore/candidate_variant.hpp"
#include "tsim/explore/explore_report.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "tsim/explore/design_space.hpp"

namespace tsim::explore {

namespace {

using namespace tsim::formats;
using namespace tsim::runner;
using Json = nlohmann::ordered_json;

std::string us(kernel::Picoseconds p) { return fmt::format("{:.2f}", static_cast<double>(p.count()) / 1e6); }
std::string buffering_name(const Candidate& c) { return std::string(to_string(c.buffering)); }
// The tasks of shared processors at high priority: "-" (none), "F" or "B".
std::string high_name(const Candidate& c) {
    return c.priority == SharedPriority::none ? "-" : c.priority == SharedPriority::forward ? "F" : "B";
}
// Which tasks of a processor are spawned first (SharedOrder): "F" (as generated mappings) or "B".
std::string first_name(const Candidate& c) { return c.order == SharedOrder::forward_first ? "F" : "B"; }
// The layout column: "folded", "split6+3" (F tasks on 6 processors, B tasks on 3) or "wrap4"
// (B_1..B_4, then the F tasks, then B_6 B_5).
std::string layout_name(const Candidate& c) {
    if (c.layout == Layout::split) return fmt::format("split{}+{}", c.forward, c.processors - c.forward);
    if (c.layout == Layout::wrapped) return fmt::format("wrap{}", c.wrap);
    return std::string(to_string(c.layout));
}
// The best's layout in words.
std::string layout_words(const Candidate& c) {
    if (c.layout == Layout::split)
        return fmt::format("split (F tasks on {}, B tasks on {} processors)", c.forward, c.processors - c.forward);
    if (c.layout == Layout::wrapped) return fmt::format("wrapped (B_1..B_{} before the F tasks, the other B tasks after)", c.wrap);
    return std::string(to_string(c.layout));
}
// The layout of a JSON point: "layout"; for a split one P_F and P_B, for a wrapped one j.
void add_layout(Json& j, const Candidate& c) {
    j["layout"] = std::string(to_string(c.layout));
    if (c.layout == Layout::wrapped) j["wrap"] = c.wrap;
    if (c.layout != Layout::split) return;
    j["forward_processors"] = c.forward;
    j["backward_processors"] = c.processors - c.forward;
}
// The boards a candidate is built of: "a+b".
std::string boards_name(const Platform& platform, const Candidate& c) { return fmt::format("{}", fmt::join(candidate_boards(platform, c), "+")); }

Json point_json(const Platform& platform, const Evaluated& x) {
    const VariantRun& r = *x.run;
    Json j = {{"processors", r.processors}, {"start", start_processor(platform, x.candidate)},
            {"buffering", buffering_name(x.candidate)}, {"period_s", r.period.seconds()},
            {"latency_s", r.latency.seconds()}, {"formula_s", r.formula.seconds()},
            {"ratio", static_cast<double>(r.period.count()) / static_cast<double>(r.formula.count())},
            {"bound_s", r.bound.seconds()}, {"c004_connections", r.c004_connections},
            {"high_priority", to_string(x.candidate.priority)}, {"boards", candidate_boards(platform, x.candidate)},
            {"order", to_string(x.candidate.order)}};
    add_layout(j, x.candidate);
    return j;
}

// "F1 a.T4, F2 a.T5, ...": where each task of a placement runs, in its mapping's order.
std::string placement_words(const VariantSpec& v) {
    std::string out;
    for (const auto& e : v.mapping.entries) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", task_name(e.task), e.processor);
    return out;
}

Json placement_json(const VariantSpec& v) {
    Json placement = Json::object();
    for (const auto& e : v.mapping.entries) placement[task_name(e.task)] = e.processor;
    return placement;
}

// The best found: the search's best candidate's point, or the climbed placement's run with the
// candidate it climbed from; each with its placement and the file written.
Json best_json(const ExploreReport& rep) {
    const SearchResult& r = rep.result;
    const Platform& platform = rep.variant.platform;
    Json best;
    if (climb_improved(rep)) {
        const ClimbResult& c = *rep.climbed;
        const Evaluated& from = r.evaluated[c.from];
        best = {{"processors", c.run.processors}, {"buffering", buffering_name(from.candidate)}, {"period_s", c.run.period.seconds()},
                {"latency_s", c.run.latency.seconds()}, {"formula_s", c.run.formula.seconds()},
                {"ratio", static_cast<double>(c.run.period.count()) / static_cast<double>(c.run.formula.count())},
                {"bound_s", c.run.bound.seconds()}, {"c004_connections", c.run.c004_connections},
                {"boards", candidate_boards(platform, from.candidate)}, {"layout", "climbed"}, {"steps", c.steps},
                {"climbed_from", point_json(platform, from)}};
    } else {
        best = point_json(platform, r.evaluated[r.front.back()]);
    }
    best["placement"] = placement_json(rep.best);
    best["experiment"] = rep.written.empty() ? Json(nullptr) : Json(rep.written);
    best["other_feeding_deadlocks"] = rep.other_feeding_deadlocks;
    return best;
}

Json climb_json(const ExploreReport& rep) {
    const ClimbResult& c = *rep.climbed;
    return {{"runs", rep.climb_runs}, {"evaluated", c.evaluated}, {"climbs", c.climbs}, {"steps", c.steps},
            {"better", climb_improved(rep)}};
}

std::string climb_line(const ExploreReport& rep) {
    const ClimbResult& c = *rep.climbed;
    const auto plural = [](std::size_t n) { return n == 1 ? "" : "s"; };
    const std::string done = fmt::format("climb: {} placements simulated in {} climb{} from the best candidates", c.evaluated,
                                         c.climbs, plural(c.climbs));
    if (!climb_improved(rep)) return done + ", none better than the search's best\n";
    return fmt::format("{}; the best above reached in {} move{} from its start\n", done, c.steps, plural(c.steps));
}

// The lowest bound of every placement simulated, the climbs' included.
kernel::Picoseconds lowest_bound(const ExploreReport& rep) {
    const kernel::Picoseconds searched = rep.result.bound;
    if (!rep.climbed || rep.climbed->bound.count() == 0) return searched;
    return std::min(searched, rep.climbed->bound);
}

// The table's line of the best found.
std::string best_line(const ExploreReport& rep) {
    const SearchResult& r = rep.result;
    const Platform& platform = rep.variant.platform;
    const bool climbed = climb_improved(rep);
    const Evaluated& from = r.evaluated[climbed ? rep.climbed->from : r.front.back()];
    const VariantRun& run = climbed ? rep.climbed->run : *from.run;
    const std::string where =
        fmt::format("from {} on boards {}, layout {}, {}-buffered, high priority: {}, spawned first: {}", start_processor(platform, from.candidate),
                    boards_name(platform, from.candidate), layout_words(from.candidate), buffering_name(from.candidate),
                    to_string(from.candidate.priority), first_name(from.candidate));
    const std::string what = climbed ? fmt::format("{} processors, climbed in {} move{} from the candidate of {} processors {}", run.processors,
                                                   rep.climbed->steps, rep.climbed->steps == 1 ? "" : "s", from.run->processors, where)
                                     : fmt::format("{} processors {}", run.processors, where);
    const kernel::Picoseconds bound = lowest_bound(rep);
    return fmt::format("best: {}: period {}, latency {}{}; lowest bound of the placements run {} (best period / bound {:.3f})\n", what,
                       us(run.period), us(run.latency), climbed ? fmt::format(", placement {}", placement_words(rep.best)) : "", us(bound),
                       static_cast<double>(run.period.count()) / static_cast<double>(bound.count()));
}

}  // namespace

bool climb_improved(const SearchResult& result, const std::optional<ClimbResult>& climbed, Objective objective) {
    return climbed && objective_of(climbed->run, objective) < objective_of(*result.evaluated[result.front.back()].run, objective);
}
bool climb_improved(const ExploreReport& rep) { return climb_improved(rep.result, rep.climbed, rep.limits.objective); }

bool other_feeding_deadlocks(const EvaluationSetting& setting, const VariantSpec& best) {
    EvaluationSetting other = setting;
    other.feeding = setting.feeding == formats::Feeding::host_fed ? formats::Feeding::free_running : formats::Feeding::host_fed;
    other.jobs = 1;
    other.done_one = {};
    return !evaluate_variants(other, 1, [&](std::size_t) { return best; }).front().has_value();
}

VariantSpec best_variant(const VariantSpec& base, const SearchResult& result, const std::optional<ClimbResult>& climbed, Objective objective,
                         std::size_t joints, formats::Algorithm algorithm) {
    if (climb_improved(result, climbed, objective)) return climbed->variant;
    return candidate_variant(base, result.evaluated[result.front.back()].candidate, joints, algorithm);
}

std::string explore_json(const ExploreReport& rep) {
    const SearchResult& r = rep.result;
    const Platform& platform = rep.variant.platform;
    const Json best = best_json(rep);
    Json out = {{"experiment", rep.experiment.name}, {"variant", to_string(rep.variant.variant)},
                {"platform", rep.variant.platform.name}, {"feeding", rep.feeding},
                {"objective", rep.objective}, {"method", r.exhaustive ? "exhaustive" : "heuristic"},
                {"why", method_sentence(r, rep.limits)}, {"space", r.space}, {"budget", rep.limits.budget},
                {"seed", rep.limits.seed}, {"best", best}, {"front", Json::array()},
                {"evaluated", r.evaluated.size()}, {"bound_s", lowest_bound(rep).seconds()}, {"candidates", Json::array()}};
    if (rep.climbed) out["climb"] = climb_json(rep);
    for (const std::size_t k : r.front) out["front"].push_back(point_json(platform, r.evaluated[k]));
    for (const auto& x : r.evaluated) {
        Json c = x.run ? point_json(platform, x)
                       : Json{{"processors", x.candidate.processors}, {"start", start_processor(platform, x.candidate)},
                              {"buffering", buffering_name(x.candidate)}, {"high_priority", to_string(x.candidate.priority)},
                              {"boards", candidate_boards(platform, x.candidate)}, {"order", to_string(x.candidate.order)}};
        if (!x.run) add_layout(c, x.candidate);
        c["deadlock"] = !x.run.has_value();
        out["candidates"].push_back(std::move(c));
    }
    return out.dump() + "\n";
}

std::string explore_table(const ExploreReport& rep) {
    const SearchResult& r = rep.result;
    std::string out = fmt::format("{}: {} on {}, {}, objective {} (times in microseconds)\n{}\n", rep.experiment.name,
                                  to_string(rep.variant.variant), rep.variant.platform.name, rep.feeding,
                                  rep.objective, method_sentence(r, rep.limits));
    out += fmt::format("{:>5} {:<10} {:<6} {:<7} {:<9} {:<4} {:<5} {:>10} {:>10} {:>10} {:>6} {:>10}  {}\n", "procs", "layout", "boards",
                       "start", "buffering", "high", "first", "period", "latency", "formula", "ratio", "bound", "front");
    const Platform& platform = rep.variant.platform;
    for (std::size_t k = 0; k < r.evaluated.size(); ++k) {
        const Evaluated& x = r.evaluated[k];
        const std::string start = start_processor(platform, x.candidate);
        if (!x.run) {
            out += fmt::format("{:>5} {:<10} {:<6} {:<7} {:<9} {:<4} {:<5} {:>10}\n", x.candidate.processors, layout_name(x.candidate),
                               boards_name(platform, x.candidate), start, buffering_name(x.candidate), high_name(x.candidate),
                               first_name(x.candidate), "deadlock");
            continue;
        }
        const bool on_front = std::find(r.front.begin(), r.front.end(), k) != r.front.end();
        const double ratio = static_cast<double>(x.run->period.count()) / static_cast<double>(x.run->formula.count());
        out += fmt::format("{:>5} {:<10} {:<6} {:<7} {:<9} {:<4} {:<5} {:>10} {:>10} {:>10} {:>6.3f} {:>10}{}\n", x.run->processors,
                           layout_name(x.candidate), boards_name(platform, x.candidate), start, buffering_name(x.candidate),
                           high_name(x.candidate), first_name(x.candidate), us(x.run->period), us(x.run->latency), us(x.run->formula),
                           ratio, us(x.run->bound), on_front ? "  *" : "");
    }
    out += best_line(rep);
    if (!rep.written.empty()) out += fmt::format("written: {} (tsim run {})\n", rep.written, rep.written);
    if (rep.climbed) out += climb_line(rep);
    return out;
}


std::string stopped_shard_json(const std::string& shard, const CandidateRecords& records, std::size_t simulated) {
    const Json j = {{"shard", shard}, {"complete", false}, {"simulated", simulated}, {"recorded", records.size()},
                    {"records", records.own_file()}};
    return j.dump() + "\n";
}

std::string stopped_shard_text(const std::string& shard, const std::string& out, const CandidateRecords& records,
                               std::size_t simulated) {
    return fmt::format("shard {}: simulated {} candidates, {} recorded in {}; stopped: the next round needs "
                       "candidates of other shards not recorded yet (rerun when they are, or without --shard)\n",
                       shard, simulated, records.size(), out);
}

}  // namespace tsim::explore
