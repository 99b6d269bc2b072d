#pragma once
// The operation graph of one task: the DAG of the floating-point operations on run-time values that
// the counting scalar (counting_scalar.hpp) records while the task runs. Leaves are run-time inputs
// (a value the task received) and known constants (a link parameter, a literal, or a value folded
// from them when the programme was built). A code generator turns the graph into instructions.
//
// Negation is not a node: it is a sign on the reference to a node and is absorbed into the
// operations that use it (a + (-b) is a subtraction, (-a) * b a product whose result carries the
// sign), as the counting rule absorbs it into the neighbouring add/sub. A sign that reaches a store
// or a square root is dropped: it would cost a change-of-sign instruction that the counts do not
// count either.
//
// Canonical order: C++ leaves the order in which a call's or an operator's arguments are evaluated
// unspecified, so two compilers record the operations of `f(a * b, c * d)` (or of Eigen's unrolled
// sums) in different orders. canonicalise() renumbers a finished graph by its structure alone:
// the declared inputs in the order of their message fields, then every operation (and constant)
// in post-order from the outputs in the order they were marked (first operand first), then the
// operations nothing uses in the order of their structure. The same task gives the same graph,
// node for node, whatever the compiler.
#include <algorithm>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "tsim/dynamics/quantity.hpp"

namespace tsim::dynamics {

enum class OpKind : std::uint8_t { input, constant, add, sub, mul, div, sqrt, sin, cos };

struct OpNode {
    OpKind kind = OpKind::input;
    Quantity section = Quantity::prediction;  // the Table 1 row the operation belongs to
    std::int32_t a = -1, b = -1;              // operand nodes (b only for binary operations)
    double value = 0;                         // a constant's value
    bool output = false;                      // sent in one of the task's messages
};

// A reference to a node with the sign the value carries.
struct OpRef {
    std::int32_t node = -1;
    bool negated = false;
};

class OpGraph {
public:
    const std::vector<OpNode>& nodes() const noexcept { return nodes_; }
    std::size_t size() const noexcept { return nodes_.size(); }

    // A known value used as an operand (one leaf per distinct value: it lives at one address).
    OpRef constant(double v) {
        auto [it, fresh] = constants_.try_emplace(v, static_cast<std::int32_t>(nodes_.size()));
        if (fresh) nodes_.push_back(OpNode{OpKind::constant, Quantity::prediction, -1, -1, v, false});
        return {it->second, false};
    }
    // A run-time value this graph did not compute: `origin` names the graph (or nullptr) and
    // `id` the node (or serial number) where it was computed, so that each is one input leaf.
    std::int32_t input(const void* origin, std::int32_t id) {
        auto [it, fresh] = inputs_.try_emplace({origin, id}, static_cast<std::int32_t>(nodes_.size()));
        if (fresh) {
            if (sealed_) throw std::logic_error("operation graph: a run-time input that no received message declared");
            nodes_.push_back(OpNode{OpKind::input, Quantity::prediction, -1, -1, 0, false});
        }
        return it->second;
    }
    // After the task's received messages declared their inputs (in field order) no other may
    // appear: canonicalise() relies on the declared order.
    void seal_inputs() noexcept { sealed_ = true; }

    // x = a op b for op in add, sub, mul, div, with the signs folded in.
    OpRef binary(OpKind op, OpRef a, OpRef b, Quantity section) {
        if (op == OpKind::sub) {
            b.negated = !b.negated;
            op = OpKind::add;
        }
        if (op == OpKind::mul || op == OpKind::div) return {push(op, a.node, b.node, section), a.negated != b.negated};
        // +-a +-b
        if (a.negated == b.negated) return {push(OpKind::add, a.node, b.node, section), a.negated};
        if (b.negated) return {push(OpKind::sub, a.node, b.node, section), false};  // a - b
        return {push(OpKind::sub, b.node, a.node, section), false};                  // b - a
    }
    OpRef unary(OpKind op, OpRef a, Quantity section) {
        const bool odd = op == OpKind::sin && a.negated;  // sin(-x) = -sin(x), cos(-x) = cos(x)
        return {push(op, a.node, -1, section), odd};
    }
    void mark_output(std::int32_t node) {
        OpNode& n = nodes_.at(static_cast<std::size_t>(node));
        if (!n.output) outputs_.push_back(node);
        n.output = true;
    }
    // Outputs in the order they were marked (their first message field).
    const std::vector<std::int32_t>& outputs() const noexcept { return outputs_; }

    // How many operations use each node as an operand.
    std::vector<std::int32_t> uses() const {
        std::vector<std::int32_t> u(nodes_.size(), 0);
        for (const OpNode& n : nodes_) {
            if (n.a >= 0) ++u[static_cast<std::size_t>(n.a)];
            if (n.b >= 0) ++u[static_cast<std::size_t>(n.b)];
        }
        return u;
    }

    // Renumbers the nodes in the canonical order (see the top of this file).
    void canonicalise() {
        std::vector<std::int32_t> order;
        order.reserve(nodes_.size());
        std::vector<bool> placed(nodes_.size(), false);
        for (std::size_t i = 0; i < nodes_.size(); ++i)
            if (nodes_[i].kind == OpKind::input) place(static_cast<std::int32_t>(i), order, placed);
        for (std::int32_t o : outputs_) visit(o, order, placed);
        for (std::int32_t r : unused_by_structure()) visit(r, order, placed);
        renumber(order);
    }

private:
    // Post-order: operands (first one first), then the node.
    void visit(std::int32_t node, std::vector<std::int32_t>& order, std::vector<bool>& placed) const {
        if (placed[static_cast<std::size_t>(node)]) return;
        const OpNode& n = nodes_[static_cast<std::size_t>(node)];
        if (n.a >= 0) visit(n.a, order, placed);
        if (n.b >= 0) visit(n.b, order, placed);
        place(node, order, placed);
    }
    static void place(std::int32_t node, std::vector<std::int32_t>& order, std::vector<bool>& placed) {
        placed[static_cast<std::size_t>(node)] = true;
        order.push_back(node);
    }

    // Operations that nothing uses and no message sends (a value a specialised link multiplies
    // by a known zero), ordered by their structure: each node's class among the nodes of its height
    // is the rank of (kind, row, value or input number, operands' classes), so equal classes are
    // equal expressions and any order among them gives the same graph.
    std::vector<std::int32_t> unused_by_structure() const {
        const std::vector<std::int32_t> u = uses();
        std::vector<std::int32_t> height(nodes_.size(), 0);
        std::int32_t top = 0;
        for (std::size_t i = 0; i < nodes_.size(); ++i) {  // operands precede their operations
            const OpNode& n = nodes_[i];
            if (n.a >= 0) height[i] = 1 + height[static_cast<std::size_t>(n.a)];
            if (n.b >= 0) height[i] = std::max(height[i], 1 + height[static_cast<std::size_t>(n.b)]);
            top = std::max(top, height[i]);
        }
        using Key = std::tuple<int, int, double, std::int64_t, std::int64_t>;
        std::vector<std::int64_t> cls(nodes_.size(), 0);
        std::vector<Key> keys(nodes_.size());
        std::int64_t input_number = 0, offset = 0;
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            const OpNode& n = nodes_[i];
            const double leaf = n.kind == OpKind::input ? static_cast<double>(input_number++) : n.value;
            keys[i] = {static_cast<int>(n.kind), static_cast<int>(n.section), leaf, -1, -1};
        }
        for (std::int32_t h = 0; h <= top; ++h) {
            std::vector<Key> level;
            for (std::size_t i = 0; i < nodes_.size(); ++i) {
                if (height[i] != h) continue;
                const OpNode& n = nodes_[i];
                if (n.a >= 0) std::get<3>(keys[i]) = cls[static_cast<std::size_t>(n.a)];
                if (n.b >= 0) std::get<4>(keys[i]) = cls[static_cast<std::size_t>(n.b)];
                level.push_back(keys[i]);
            }
            std::sort(level.begin(), level.end());
            level.erase(std::unique(level.begin(), level.end()), level.end());
            for (std::size_t i = 0; i < nodes_.size(); ++i)
                if (height[i] == h)
                    cls[i] = offset + (std::lower_bound(level.begin(), level.end(), keys[i]) - level.begin());
            offset += static_cast<std::int64_t>(level.size());
        }
        std::vector<std::int32_t> roots;
        for (std::size_t i = 0; i < nodes_.size(); ++i)
            if (u[i] == 0 && !nodes_[i].output && nodes_[i].kind != OpKind::input) roots.push_back(static_cast<std::int32_t>(i));
        std::stable_sort(roots.begin(), roots.end(), [&](std::int32_t x, std::int32_t y) {
            return cls[static_cast<std::size_t>(x)] < cls[static_cast<std::size_t>(y)];
        });
        return roots;
    }

    // Node order[k] becomes node k.
    void renumber(const std::vector<std::int32_t>& order) {
        if (order.size() != nodes_.size()) throw std::logic_error("operation graph: a node no output or root reaches");
        std::vector<std::int32_t> to(nodes_.size(), -1);
        for (std::size_t k = 0; k < order.size(); ++k) to[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
        auto map = [&](std::int32_t x) { return x < 0 ? x : to[static_cast<std::size_t>(x)]; };
        std::vector<OpNode> nodes;
        nodes.reserve(order.size());
        for (std::int32_t old : order) {
            OpNode n = nodes_[static_cast<std::size_t>(old)];
            n.a = map(n.a);
            n.b = map(n.b);
            nodes.push_back(n);
        }
        nodes_ = std::move(nodes);
        for (auto& [v, node] : constants_) node = map(node);
        for (auto& [key, node] : inputs_) node = map(node);
        for (std::int32_t& o : outputs_) o = map(o);
    }

    std::int32_t push(OpKind op, std::int32_t a, std::int32_t b, Quantity section) {
        nodes_.push_back(OpNode{op, section, a, b, 0, false});
        return static_cast<std::int32_t>(nodes_.size() - 1);
    }

    std::vector<OpNode> nodes_;
    std::map<double, std::int32_t> constants_;
    std::map<std::pair<const void*, std::int32_t>, std::int32_t> inputs_;
    std::vector<std::int32_t> outputs_;
    bool sealed_ = false;
};

// The graphs of one link's tasks, as LinkCounts holds their counts (operation_counts.hpp).
struct LinkGraphs {
    OpGraph forward, backward;
    OpGraph predict_forward_input, predict_backward_input, predict_own_forward_input;
};

}  // namespace tsim::dynamics
