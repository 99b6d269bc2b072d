#include "tsim/explore/candidate_variant.hpp"
#include "tsim/explore/climb.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "tsim/explore/board_subset.hpp"
#include "tsim/network/crossbar_assignment.hpp"
#include "tsim/network/link_graph.hpp"
#include "tsim/network/placement.hpp"
#include "tsim/runner/steady_state.hpp"

namespace tsim::explore {

namespace {

using Entries = std::vector<formats::MappingEntry>;

// The neighbours of `entries` on `platform` (climb.hpp): swaps, then moves to unused processors.
std::vector<Entries> neighbours(const Entries& entries, const formats::Platform& platform) {
    std::vector<Entries> out;
    for (std::size_t i = 0; i < entries.size(); ++i)
        for (std::size_t j = i + 1; j < entries.size(); ++j)
            if (entries[i].processor != entries[j].processor) {
                auto n = entries;
                std::swap(n[i].processor, n[j].processor);
                out.push_back(std::move(n));
            }
    std::set<std::string> used;
    for (const auto& e : entries) used.insert(e.processor);
    for (std::size_t i = 0; i < entries.size(); ++i)
        for (const auto& p : platform.processors)
            if (!used.contains(p.name)) {
                auto n = entries;
                n[i].processor = p.name;
                out.push_back(std::move(n));
            }
    return out;
}

// What decides a placement's run, as text: the processors of its boards, its buffering, and each
// entry's task, processor and priority in the entries' (spawn) order. The C004 connections are
// made from these (network::program_platform), so two placements of one key run alike.
std::string placement_key(const formats::VariantSpec& v) {
    std::string key = fmt::format("{} {}", v.platform.processors.size(), to_string(v.mapping.buffering));
    for (const auto& e : v.mapping.entries)
        key += fmt::format(" {}@{}{}", formats::task_name(e.task), e.processor, e.priority == formats::TaskPriority::high ? "!" : "");
    return key;
}

// Which processor each task is on, whatever the buffering, priorities and spawn order.
std::string assignment_key(const formats::VariantSpec& v) {
    std::map<std::string, std::string> on;
    for (const auto& e : v.mapping.entries) on[formats::task_name(e.task)] = e.processor;
    std::string key = fmt::format("{}", v.platform.processors.size());
    for (const auto& [task, processor] : on) key += fmt::format(" {}@{}", task, processor);
    return key;
}

// Every placement simulated, by the search or a climb, with its run (none: deadlocked), so that
// none is simulated twice.
using Memo = std::map<std::string, std::optional<runner::VariantRun>>;

// How many neighbours a climb looks at before it moves to the best of them, if better than where
// it is: a fixed number, so that the path does not depend on the threads; a fifth or so of a
// placement's neighbours (138 for 12 tasks on 12 of 18 processors), so that a climb moves after
// a few dozen runs instead of after all of them.
constexpr std::size_t climb_batch = 24;

// The neighbours that take a task off the busiest processor (or put one on it) first.
void busiest_first(std::vector<Entries>& next, const Entries& current, const runner::VariantRun& run) {
    const auto busiest = std::max_element(run.cpus.begin(), run.cpus.end(), [](const auto& a, const auto& b) { return a.utilisation < b.utilisation; });
    if (busiest == run.cpus.end()) return;
    const std::string name = busiest->name;
    std::stable_partition(next.begin(), next.end(), [&](const Entries& n) {
        for (std::size_t i = 0; i < n.size(); ++i)
            if (n[i].processor != current[i].processor && (n[i].processor == name || current[i].processor == name)) return true;
        return false;
    });
}

struct Climber {
    const EvaluationSetting& s;
    Objective objective;
    Memo memo;
    std::set<std::string> visited;  // placements a climb stood on
    std::size_t spent = 0;          // placements simulated by the climbs
    kernel::Picoseconds bound;      // the lowest bound of those

    // One climb from `start` until a local optimum or `runs` placements simulated in all.
    ClimbResult climb_from(const Evaluated& start, std::size_t from, std::size_t runs) {
        const std::size_t joints = s.robot.joints();
        ClimbResult out{candidate_variant(s.base, start.candidate, joints, s.experiment.algorithm), *start.run, 0, 0, 1, from, {}};
        // The neighbours are placed on the candidate's boards with the base's C004 setting: "auto"
        // gets the connections made for each neighbour, as the candidates of the space do.
        formats::VariantSpec unconnected = s.base;
        unconnected.platform = first_boards(s.base.platform, start.candidate.boards);
        const std::size_t batch = climb_batch;
        visited.insert(placement_key(out.variant));
        bool moved = true;
        while (moved && spent < runs) {
            moved = false;
            auto next = neighbours(out.variant.mapping.entries, unconnected.platform);
            busiest_first(next, out.variant.mapping.entries, out.run);
            for (std::size_t from = 0; from < next.size() && spent < runs && !moved; from += batch) {
                std::vector<formats::VariantSpec> variants;
                for (std::size_t k = from; k < std::min(next.size(), from + batch); ++k) {
                    formats::VariantSpec v = unconnected;
                    v.mapping = out.variant.mapping;
                    v.mapping.entries = next[k];
                    // A neighbour some message of which has no route (the space's candidates always
                    // have one; a swap or a move may not, on a platform of few links) is left out.
                    try {
                        v.platform = network::program_platform(v.mapping, joints, v.platform, s.experiment.algorithm);
                        network::place_tasks(v.mapping, joints, v.platform, network::link_graph(v.platform), s.experiment.algorithm);
                    } catch (const formats::InputError&) {
                        continue;  // not simulated, not counted
                    }
                    variants.push_back(std::move(v));
                }
                // Those not in the memo are simulated, at most the runs left.
                std::vector<std::size_t> unknown;
                std::vector<std::string> keys;
                for (std::size_t k = 0; k < variants.size(); ++k) {
                    keys.push_back(placement_key(variants[k]));
                    if (!memo.contains(keys[k]) && std::find_if(unknown.begin(), unknown.end(), [&](std::size_t u) { return keys[u] == keys[k]; }) == unknown.end())
                        unknown.push_back(k);
                }
                if (unknown.size() > runs - spent) unknown.resize(runs - spent);
                auto results = evaluate_variants(s, unknown.size(), [&](std::size_t u) { return variants[unknown[u]]; });
                for (std::size_t u = 0; u < unknown.size(); ++u) {
                    if (results[u] && (bound.count() == 0 || results[u]->bound < bound)) bound = results[u]->bound;
                    memo.emplace(keys[unknown[u]], std::move(results[u]));
                }
                spent += unknown.size();
                out.evaluated += unknown.size();
                std::optional<std::size_t> best;
                kernel::Picoseconds best_value = objective_of(out.run, objective);
                for (std::size_t k = 0; k < variants.size(); ++k) {
                    const auto found = memo.find(keys[k]);
                    if (found == memo.end() || !found->second || !runner::steady(*found->second)) continue;
                    if (objective_of(*found->second, objective) < best_value) {
                        best = k;
                        best_value = objective_of(*found->second, objective);
                    }
                }
                if (!best) continue;
                out.run = *memo.at(keys[*best]);
                out.variant = std::move(variants[*best]);
                visited.insert(keys[*best]);
                ++out.steps;
                moved = true;
            }
        }
        return out;
    }
};

}  // namespace

ClimbResult climb(const EvaluationSetting& s, const std::vector<Evaluated>& evaluated, Objective objective, std::size_t runs) {
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < evaluated.size(); ++k)
        if (evaluated[k].run && runner::steady(*evaluated[k].run)) order.push_back(k);
    if (order.empty()) throw std::logic_error("tsim explore: a climb with no candidate that ran");
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return objective_of(*evaluated[a].run, objective) < objective_of(*evaluated[b].run, objective);
    });
    // The best candidate of each assignment of tasks to processors first (candidates that differ
    // only in buffering, priorities or spawn order mostly climb to the same optimum), then the others.
    std::set<std::string> assigned;
    std::stable_partition(order.begin(), order.end(), [&](std::size_t k) {
        return assigned.insert(assignment_key(candidate_variant(s.base, evaluated[k].candidate, s.robot.joints(), s.experiment.algorithm))).second;
    });
    Climber climber{s, objective, {}, {}, 0, {}};
    // The search's candidates are in the memo: a neighbour that is one of them is not run again.
    for (const auto& e : evaluated) climber.memo.emplace(placement_key(candidate_variant(s.base, e.candidate, s.robot.joints(), s.experiment.algorithm)), e.run);
    std::optional<ClimbResult> best;
    std::size_t climbs = 0;
    for (const std::size_t k : order) {
        if (climber.spent >= runs) break;
        const std::string key = placement_key(candidate_variant(s.base, evaluated[k].candidate, s.robot.joints(), s.experiment.algorithm));
        if (climber.visited.contains(key)) continue;  // an earlier climb stood here: it would go the same way
        ClimbResult c = climber.climb_from(evaluated[k], k, runs);
        ++climbs;
        if (!best || objective_of(c.run, objective) < objective_of(best->run, objective)) best = std::move(c);
    }
    // No climb was made (`runs` spent before the first): the search's best, reached in 0 steps.
    if (!best) best = climber.climb_from(evaluated[order.front()], order.front(), 0);
    best->evaluated = climber.spent;
    best->bound = climber.bound;
    best->climbs = climbs;
    return *best;
}

}  // namespace tsim::explore
