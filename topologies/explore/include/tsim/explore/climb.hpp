#pragma once
// Hill climbs over explicit placements from the candidates of the search, the best first (part
// of every `tsim explore` search: --climb RUNS, default_climb_runs; 0 for none). The design space
// (design_space.hpp) holds placements of a few shapes (folded, split, wrapped); the climb leaves
// them: a neighbour of a placement is every swap of two tasks' processors, then every move of one
// task to a processor no task uses, of the candidate's boards, in the mapping entries' order
// (each with the C004 connections made for it where the platform's are "auto"), those that take
// a task off or onto the busiest processor (by the run's CPU utilisation) first. A climb looks at
// the neighbours climb_batch at a time (climb.cpp) and moves to the one of the smallest objective
// among them if it is smaller than the current one (of equal ones the first), else looks at the
// next batch; it stops when no neighbour is better, and the next starts from the next best
// candidate (by the objective, of equal ones the first in the space's order; the best of each
// assignment of tasks to processors before the others) not stood on by an earlier climb, until
// the runs are spent. A memo of every placement simulated (the search's
// candidates included) means none is simulated twice: a neighbour found there costs no run. A
// run below its bound (runner::steady, tsim/runner/steady_state.hpp) is never moved to. The result is the best
// placement reached. Deterministic: each batch depends only on earlier results, so the result is
// the same whatever the threads.
//
// Why: measured on the default job (topologies/explore/README.md, "The climb"), the space's
// shapes miss placements 1-30% faster than its best, which the climbs reach.
#include <cstddef>
#include <vector>

#include "tsim/explore/design_space.hpp"

namespace tsim::explore {

// The runs of the climb of a search with no --climb (topologies/explore/README.md, "The climb").
inline constexpr std::size_t default_climb_runs = 1000;

struct ClimbResult {
    formats::VariantSpec variant;  // the placement reached, as it runs (explicit mapping, C004s written)
    runner::VariantRun run;        // its run
    std::size_t evaluated = 0;     // placements simulated by every climb (those found in the memo not counted)
    std::size_t steps = 0;         // moves the climb to this placement took (0: its start was a local optimum)
    std::size_t climbs = 0;        // climbs made (from the best candidate, the second best, ...)
    std::size_t from = 0;          // the index in the search's `evaluated` of the candidate it climbed from
    kernel::Picoseconds bound;     // the lowest bound (period_bound.hpp) of the placements the climbs simulated; zero if none
};

// `evaluated`: the search's candidates (at least one ran).
ClimbResult climb(const EvaluationSetting& setting, const std::vector<Evaluated>& evaluated, Objective objective, std::size_t runs);

}  // namespace tsim::explore
