#pragma once
// The design space of `tsim explore`: the candidates of one variant on one
// platform, each simulated. A candidate is the variant's generated placement folded onto P
// processors (consecutive tasks share a CPU, as "fold" does: slot s of the `needed` goes to
// processor s * P / needed along the pipeline order), for P = 1 .. the processors the variant
// needs (at most the platform's), laid from position `start` of the pipeline order (0: the
// host's processor, as the generated mappings; later starts move where the pipeline crosses
// from board to board, and away from the host), single- or double-buffered, its C004s
// configured for that placement when the platform's are "auto" (crossbar_assignment.hpp).
// Where tasks share a processor, which of them run at high priority: none (every task low, as
// the paper's), the F tasks of each shared processor, or its B tasks (a high priority task runs
// until it blocks, never timesliced: it decides how F_i of one sample and B_i of an earlier one
// interleave). On a platform of several boards, the number of boards k = 1 .. its boards: the
// platform truncated to the k nearest the host along the cables (board_subset.hpp), with the
// candidates of k boards that use a processor of the k-th (the others are those of fewer
// boards). design_space(Variant, ...) gives one board count's placements and buffering;
// design_space(VariantSpec, ...) the whole space: for fast9x2's prediction version of a 6-joint
// arm 90 placements x 4 on one board + 210 reaching the second (196 of them shared, x 4) = 1158;
// search.hpp decides which are run, none is estimated. Where tasks of one priority share a
// processor (every task low), which are spawned first: F (as the generated mappings) or B.
// After them the split placements of the prediction version (split_layout.hpp: F tasks on P_F
// processors, then B tasks on P_B), on 1 .. its boards, 432 x 2 buffering = 864 more on fast9x2,
// then the wrapped ones (j = 1..N-1 from every start: 5 x 7 x 2 = 70 more): 2092. Outside the
// space: other placements than these three families, crossbar settings other than the greedy's
// (climb.hpp searches explicit placements from the best candidates).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tsim/dynamics/robot.hpp"
#include "tsim/formats/experiment.hpp"
#include "tsim/network/link_graph.hpp"
#include "tsim/network/platform_network.hpp"
#include "tsim/runner/variant_run.hpp"

namespace tsim::explore {

// Which tasks of a processor that runs more than one run at high priority (the others low).
enum class SharedPriority { none, forward, backward };
std::string_view to_string(SharedPriority priority);

// Which tasks of a processor that runs more than one at the same priority are spawned first
// (the order of their mapping entries, topologies/formats/README.md): its F tasks (as the
// generated mappings) or its B tasks. Spawned first is first in the T805's ready queue, so it
// runs first when both are ready at once; after that they are served first come first served.
enum class SharedOrder { forward_first, backward_first };
std::string_view to_string(SharedOrder order);

// How the tasks are laid along the pipeline order: the generated placement folded (F_1 B_1 F_2
// B_2 ..., the paper's), split (F_1 .. F_N on P_F processors, then B_N .. B_1 on the rest), or
// wrapped (B_1 .. B_j, then F_1 .. F_N, then B_N .. B_{j+1}, one task per processor; both in
// split_layout.hpp).
enum class Layout { folded, split, wrapped };
std::string_view to_string(Layout layout);

// One point of the design space. Nine fields, several of one type: build it with designated
// initializers ({.processors = 8, .buffering = Buffering::double_, .start = 1}), the fields not named
// at their defaults, so that a reader sees which number is which.
struct Candidate {
    std::size_t processors = 0;  // P: the CPUs the tasks are folded onto
    formats::Buffering buffering = formats::Buffering::single;
    std::size_t start = 0;       // the position along the pipeline order of the first slot
    SharedPriority priority = SharedPriority::none;
    std::size_t boards = 0;      // k: on the first k boards (first_boards); 0: all the platform's
    SharedOrder order = SharedOrder::forward_first;
    Layout layout = Layout::folded;
    std::size_t forward = 0;     // split: P_F, the processors of the F tasks (the B tasks' are P - P_F); wrapped: N (one F task a processor); folded: 0
    std::size_t wrap = 0;        // wrapped: j, the B tasks laid before the F tasks (B_1 .. B_j); otherwise 0

    friend bool operator==(const Candidate&, const Candidate&) = default;
};

// The placements and buffering of `variant` on `platform_processors` processors in a fixed order
// (P ascending, then start, single before double), every task at low priority, all boards.
std::vector<Candidate> design_space(formats::Variant variant, std::size_t joints, std::size_t platform_processors);
// The whole space of `base` on its platform, in a fixed order: boards ascending, then as above,
// each placement with its priorities (none, forward, backward; only none where no processor
// runs two tasks), then, where a processor runs two, every task low with its B tasks spawned
// first (only then do an F and a B task share a processor at one priority: with F or B tasks
// high, those of one priority are all F or all B); then the split placements (split_space),
// boards ascending, every task low; then the wrapped ones (wrapped_space) likewise. Of equal
// points the Pareto front keeps the first: folded, fewer boards, low priority, F first.
std::vector<Candidate> design_space(const formats::VariantSpec& base, std::size_t joints);

// The pipeline order of `platform` (its processors' indices) from the processor the host is on, as
// the generated mappings lay it: a candidate's `start` is a position along it.
std::vector<std::size_t> pipeline_from_host(const formats::Platform& platform, const network::LinkGraph& graph);

// What a space searches, for the method sentence: "P = 1..12 processors from every start, single
// or double buffering, F or B tasks of a shared processor at high priority, 1..2 boards".
std::string space_dimensions(const std::vector<Candidate>& space);

// A candidate's run, or none when it deadlocked (single-buffered messages sharing a link can
// block each other: such a candidate is infeasible, not an error of the search).
struct Evaluated {
    Candidate candidate;
    std::optional<runner::VariantRun> run;
};

// What one evaluation needs besides the candidates.
struct EvaluationSetting {
    const formats::Experiment& experiment;
    const formats::VariantSpec& base;
    const dynamics::Robot& robot;
    const network::HardwareSet& hardware;
    std::size_t samples = 0;
    formats::Feeding feeding = formats::Feeding::free_running;
    unsigned jobs = 1;
    // Called once per candidate simulated, one call at a time (for a progress bar); may be empty.
    std::function<void()> done_one = {};
};

// The variants variant_at(0 .. count - 1) simulated as evaluate's candidates are; none where one
// deadlocked. Results in index order, the same whatever `jobs`; bad input is rethrown.
std::vector<std::optional<runner::VariantRun>> evaluate_variants(const EvaluationSetting& setting, std::size_t count,
                                                        const std::function<formats::VariantSpec(std::size_t)>& variant_at);
// `candidates` simulated for `samples` samples, fed as `feeding`, on `jobs` threads; results in
// the candidates' order, so the same whatever `jobs`. Bad input (InputError) is rethrown.
std::vector<Evaluated> evaluate(const EvaluationSetting& setting, const std::vector<Candidate>& candidates);

// What the search minimises: the steady-state period or the latency (the run report's).
enum class Objective { period, latency };
kernel::Picoseconds objective_of(const runner::VariantRun& run, Objective objective);

// A run below its placement's lower bound has not reached its steady state in the samples
// simulated (runner::steady, tsim/runner/steady_state.hpp), so its period is not that of the
// placement: it is shown, but the front, the best and the climbs pass it over.

// The indices of the Pareto front of processors (used by F and B tasks) against the objective,
// among the candidates that ran and are steady: no other candidate has at most as many processors and a smaller
// objective, or fewer and one as small; ascending by processors (so the last is the best), and
// of equal points the first in candidate order.
std::vector<std::size_t> pareto_front(const std::vector<Evaluated>& evaluated, Objective objective = Objective::period);

}  // namespace tsim::explore
