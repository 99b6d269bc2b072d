#include "tsim/runner/period_bound.hpp"

#include <algorithm>
#include <map>

#include "tsim/programs/link_stream.hpp"

namespace tsim::topologies {

namespace {

// The fastest link between two transputers on the platform (a bound: no message goes faster).
sim::LinkSpeed fastest_link(const Platform& platform) {
    std::optional<sim::LinkSpeed> best;
    for (const auto& c : platform.connections)
        if (c.kind != ConnectionKind::host && (!best || c.speed.mbit_s() > best->mbit_s())) best = c.speed;
    return best ? *best : *platform.link_speed;
}

}  // namespace

sim::Picoseconds period_bound(const Platform& platform, const Placement& placement, Buffering buffering,
                              const ComponentTimes& components, const HardwareSet& hardware, std::size_t scalar_bytes) {
    const std::size_t joints = components.forward.size();
    const auto compute = [&](std::size_t task) { return task < joints ? components.forward[task] : components.backward[task - joints]; };
    std::map<std::size_t, sim::Picoseconds> cpu;  // node -> compute placed on it
    for (std::size_t t = 0; t < 2 * joints; ++t) cpu[placement.node_of_task[t]] += compute(t);
    sim::Picoseconds bound = sim::Picoseconds::zero();
    for (const auto& [node, total] : cpu) bound = std::max(bound, total);

    // Per task, its largest message to another transputer, in bytes.
    std::map<std::size_t, std::size_t> largest;  // task index -> bytes
    for (const auto& m : placement.messages) {
        const std::size_t from = task_index(m.message.from, joints), to = task_index(m.message.to, joints);
        if (from >= 2 * joints || to >= 2 * joints || placement.node_of_task[from] == placement.node_of_task[to]) continue;
        largest[from] = std::max(largest[from], message_scalars(m.message.kind) * scalar_bytes);
    }
    sim::LinkStream stream{hardware.link, hardware.cpu, hardware.c004, fastest_link(platform), false, 0, 0};
    std::map<std::size_t, sim::Picoseconds> direct;  // bytes -> one direct-link transfer
    for (const auto& [task, bytes] : largest) {
        if (!direct.contains(bytes)) {
            stream.bytes = bytes;
            direct[bytes] = sim::stream_over_link(stream).elapsed;
        }
        const sim::Picoseconds transfer = direct[bytes];
        bound = std::max(bound, buffering == Buffering::single ? compute(task) + transfer : transfer);
    }
    return bound;
}

}  // namespace tsim::topologies
