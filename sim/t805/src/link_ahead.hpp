#pragma once
// Private to link.cpp and link_ahead.cpp: what LinkModel::per_message keeps per link.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "tsim/kernel/kernel.hpp"
#include "tsim/t805/link.hpp"

namespace tsim::sim {

// The private time and events of a copy of a link replaying a transfer. An event due at the
// current time gets the next sequence number: it runs after every event already due then, as the
// kernel's ring of current events runs after its queue's. Each event keeps when it was scheduled,
// which places it against the kernel's events at the moment of a disturbance. A transfer has at
// most a few events pending, so a vector searched for the earliest is enough.
struct Link::Clock {
    struct Pending {
        Picoseconds at;
        Picoseconds scheduled;
        std::uint64_t sequence;
        Action action;
    };
    std::vector<Pending> pending;
    Picoseconds now;
    std::uint64_t executed = 0;  // events run since the copy started
    std::uint64_t next_sequence = 0;

    void push(Picoseconds at, Action action) { pending.push_back({at, now, next_sequence++, action}); }
    // Runs the earliest pending event; pending must not be empty.
    void step() {
        const auto e = earliest();
        const Pending p = *e;
        pending.erase(e);
        now = p.at;
        ++executed;
        p.action();
    }
    // The earliest pending event (by time, then sequence); pending must not be empty.
    std::vector<Pending>::iterator earliest() {
        return std::min_element(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) {
            return a.at < b.at || (a.at == b.at && a.sequence < b.sequence);
        });
    }
};

namespace link_ahead {

// The rest of an undisturbed transfer as the per-byte rules give it (Link::run_ahead).
struct Plan {
    std::size_t bytes = 0;        // data packets and acknowledges still to come
    Picoseconds last_ack;         // the receiver acknowledges the last byte
    Picoseconds output_done;      // the sender recognises that acknowledge
    Picoseconds input_done;       // the receiver has stored the last byte
    Picoseconds data_wire_free;   // the last data packet's end on the sender's wire
    Picoseconds ack_wire_free;    // the last acknowledge's end on the receiver's wire
    Picoseconds last_byte_end;    // the last data packet's end at the receiver
    std::uint64_t events = 0;     // per-byte events from the plan to the last acknowledge, inclusive
    // The times of the chain's last events (up to `tail_length`), the last at last_ack: the kernel
    // runs one event at each, each scheduled by the one before, as the per-byte chain schedules
    // them, so that the completions are scheduled at the per-byte moment and at the per-byte place
    // among the events due then (sim/README.md, "Simulating it").
    static constexpr std::size_t tail_length = 3;
    std::array<Picoseconds, tail_length> tail{};
    std::size_t tail_size = 0;
};

}  // namespace link_ahead

// A transfer worked out ahead, and the copy of the link that replays it per byte if the other
// direction disturbs it.
struct Link::Ahead {
    explicit Ahead(const Link& real) : copy(new Link(real, clock)) {}

    link_ahead::Plan plan;
    bool active = false;
    bool disturbed = false;   // the other direction's first packet comes before the last acknowledge
    Picoseconds disturbed_at; // when its output started
    int sender = 0;           // the side whose output was worked out
    Picoseconds started;      // when: the sender had just recognised an acknowledge
    TimerId finish = 0;       // the pending kernel event of the tail
    std::size_t stage = 0;    // tail events run so far
    Clock clock;
    std::unique_ptr<Link> copy;
};

}  // namespace tsim::sim
