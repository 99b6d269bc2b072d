#pragma once
// Operation counts of each task instance, measured by running the tasks with the counting scalar
// (counting_scalar.hpp explains what is counted). They depend on the link's structure, not on the
// state: first link (base frame constant), last link (tip constants), zero or +-1 DH terms, zero
// mass or centre of mass, prismatic joints. A simulator turns them into processor time.
#include <cstddef>
#include <vector>

#include "tsim/dynamics/counting_scalar.hpp"
#include "tsim/dynamics/link_model.hpp"
#include "tsim/dynamics/operation_graph.hpp"
#include "tsim/dynamics/predictor.hpp"
#include "tsim/dynamics/sequential.hpp"

namespace tsim::dynamics {

struct LinkCounts {
    TaskCounts forward;   // F_i
    TaskCounts backward;  // B_i
    // The prediction versions' extra work of extrapolating a neighbour's message (zero for `hold`
    // and where the input is a constant of the chain's ends): F_i's input from F_{i-1}, B_i's input
    // from B_{i+1}, and B_i's input from F_i (2N version only).
    OpCounts predict_forward_input, predict_backward_input, predict_own_forward_input;
};

namespace detail {

// Every scalar of a message made a run-time value.
template <class M>
M runtime_message(OpRecorder& recorder) {
    M m;
    double v = 0.25;
    for_each_scalar([&](Counted& x) { x = Counted::runtime(v += 0.125, recorder); }, m);
    return m;
}

inline HostToForward<Counted> runtime_joint(OpRecorder& recorder) { return runtime_message<HostToForward<Counted>>(recorder); }

// Starts recording one task into `graph` (nullptr: count only).
inline void start_task(OpRecorder& recorder, OpGraph* graph) {
    recorder.target(nullptr);
    recorder.graph(graph);
}

// Starts recording one task that receives `messages`: their run-time scalars are the graph's
// inputs, declared in field order (operation_graph.hpp, canonical order).
template <class... M>
void begin_task(OpRecorder& recorder, OpGraph* graph, const M&... messages) {
    start_task(recorder, graph);
    if (graph == nullptr) return;
    auto declare = [graph](const Counted& x) {
        if (!x.known()) (void)graph->input(x.origin(), x.node());
    };
    (for_each_scalar(declare, messages), ...);
    graph->seal_inputs();
}

// Ends the task: the scalars of `messages` that `graph` computed are its outputs, and the graph
// is put in its canonical order.
template <class... M>
void finish_task(OpRecorder& recorder, OpGraph* graph, const M&... messages) {
    start_task(recorder, nullptr);
    if (graph == nullptr) return;
    auto mark = [graph](const Counted& x) {
        if (x.origin() == graph) graph->mark_output(x.node());
    };
    (for_each_scalar(mark, messages), ...);
    graph->canonicalise();
}

template <class M>
OpCounts prediction_counts(const M& message, Predictor predictor, OpRecorder& recorder, OpGraph* graph = nullptr) {
    TaskCounts counts;
    CountingProbe probe{recorder, counts};
    begin_task(recorder, graph, message);
    const M predicted = predict(History<M>::filled(message), predictor, probe);
    finish_task(recorder, graph, predicted);
    return counts[Quantity::prediction];
}

// The graph of `graphs`'s entry `i` selected by `member`, or nullptr when graphs are not recorded.
inline OpGraph* graph_of(std::vector<LinkGraphs>* graphs, std::size_t i, OpGraph LinkGraphs::*member) {
    return graphs == nullptr ? nullptr : &((*graphs)[i].*member);
}

}  // namespace detail

// Counts for each link of `robot`, each task seeing the structure of the messages it receives in
// the exact sweep (the prediction versions pass the same structure: a predicted structural zero
// stays zero). With `graphs`, each task's operation graph is recorded there too.
inline std::vector<LinkCounts> count_link_operations(const Robot& robot, Predictor predictor = Predictor::linear,
                                                     std::vector<LinkGraphs>* graphs = nullptr) {
    const RobotModel<Counted> model = make_robot_model<Counted>(robot);
    const std::size_t n = model.joints();
    OpRecorder recorder;
    std::vector<LinkCounts> counts(n);
    if (graphs != nullptr) graphs->assign(n, LinkGraphs{});
    Sweep<Counted> sweep;
    sweep.forward.resize(n);
    sweep.backward.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        CountingProbe probe{recorder, counts[i].forward};
        const HostToForward<Counted> joint = detail::runtime_joint(recorder);
        OpGraph* graph = detail::graph_of(graphs, i, &LinkGraphs::forward);
        const ForwardToForward<Counted> previous = i == 0 ? base_frame<Counted>() : sweep.forward[i - 1].to_next;
        detail::begin_task(recorder, graph, joint, previous);
        sweep.forward[i] = forward_task(model.links[i], joint, previous, probe);
        const ForwardOutputs<Counted>& out = sweep.forward[i];
        detail::finish_task(recorder, graph, out.to_next, out.to_backward, out.to_previous_backward);
    }
    for (std::size_t k = n; k-- > 0;) {
        const bool last = k + 1 == n;
        CountingProbe probe{recorder, counts[k].backward};
        OpGraph* graph = detail::graph_of(graphs, k, &LinkGraphs::backward);
        const ForwardToBackward<Counted>& own = sweep.forward[k].to_backward;
        const BackwardToBackward<Counted> next = last ? tip_backward<Counted>() : sweep.backward[k + 1].to_previous;
        const NextForwardToBackward<Counted> frame = last ? tip_frame<Counted>() : sweep.forward[k + 1].to_previous_backward;
        detail::begin_task(recorder, graph, own, next, frame);
        sweep.backward[k] = backward_task(model.links[k], model.gravity, own, next, frame, probe);
        detail::finish_task(recorder, graph, sweep.backward[k].to_previous, sweep.backward[k].to_host);
    }
    using detail::graph_of;
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0)
            counts[i].predict_forward_input = detail::prediction_counts(
                sweep.forward[i - 1].to_next, predictor, recorder, graph_of(graphs, i, &LinkGraphs::predict_forward_input));
        if (i + 1 < n)
            counts[i].predict_backward_input = detail::prediction_counts(
                sweep.backward[i + 1].to_previous, predictor, recorder, graph_of(graphs, i, &LinkGraphs::predict_backward_input));
        counts[i].predict_own_forward_input = detail::prediction_counts(
            sweep.forward[i].to_backward, predictor, recorder, graph_of(graphs, i, &LinkGraphs::predict_own_forward_input));
    }
    return counts;
}

// A general link: revolute, every DH parameter, mass, centre-of-mass and inertia entry and gravity
// component non-zero and not +-1, in the middle of a chain (every input a run-time value), followed
// by another such link. This is the case the paper's Table 1 describes.
inline Link general_link() {
    Link link;
    link.joint = JointType::revolute;
    link.dh = {0.3, 0.7, 0.2, 0.1};
    link.mass = 2.5;
    link.com = {0.11, -0.07, 0.05};
    link.inertia << 0.31, 0.02, -0.03, 0.02, 0.27, 0.04, -0.03, 0.04, 0.22;
    return link;
}

// With `graphs`, each task's operation graph is recorded there too.
inline LinkCounts count_general_link(Predictor predictor = Predictor::linear, LinkGraphs* graphs = nullptr) {
    Robot robot;
    robot.gravity = {0.3, -0.4, -9.7};
    robot.links = {general_link(), general_link()};
    const RobotModel<Counted> model = make_robot_model<Counted>(robot);
    OpRecorder recorder;
    LinkCounts counts;
    auto graph = [graphs](OpGraph LinkGraphs::*member) { return graphs == nullptr ? nullptr : &(graphs->*member); };
    const auto previous = detail::runtime_message<ForwardToForward<Counted>>(recorder);
    ForwardOutputs<Counted> own;
    {
        CountingProbe probe{recorder, counts.forward};
        const HostToForward<Counted> joint = detail::runtime_joint(recorder);
        detail::begin_task(recorder, graph(&LinkGraphs::forward), joint, previous);
        own = forward_task(model.links[0], joint, previous, probe);
        detail::finish_task(recorder, graph(&LinkGraphs::forward), own.to_next, own.to_backward, own.to_previous_backward);
    }
    TaskCounts unused;
    CountingProbe next_probe{recorder, unused};
    detail::start_task(recorder, nullptr);
    const ForwardOutputs<Counted> next = forward_task(model.links[1], detail::runtime_joint(recorder), own.to_next, next_probe);
    const auto next_backward = detail::runtime_message<BackwardToBackward<Counted>>(recorder);
    {
        CountingProbe probe{recorder, counts.backward};
        detail::begin_task(recorder, graph(&LinkGraphs::backward), own.to_backward, next_backward, next.to_previous_backward);
        const BackwardOutputs<Counted> out =
            backward_task(model.links[0], model.gravity, own.to_backward, next_backward, next.to_previous_backward, probe);
        detail::finish_task(recorder, graph(&LinkGraphs::backward), out.to_previous, out.to_host);
    }
    counts.predict_forward_input = detail::prediction_counts(previous, predictor, recorder, graph(&LinkGraphs::predict_forward_input));
    counts.predict_backward_input =
        detail::prediction_counts(next_backward, predictor, recorder, graph(&LinkGraphs::predict_backward_input));
    counts.predict_own_forward_input =
        detail::prediction_counts(own.to_backward, predictor, recorder, graph(&LinkGraphs::predict_own_forward_input));
    return counts;
}

}  // namespace tsim::dynamics
