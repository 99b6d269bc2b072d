#pragma once
// Private to link.cpp and link_ahead.cpp: what LinkModel::per_message keeps per link.
#include <cstdint>
#include <memory>

#include "tsim/kernel/event_queue.hpp"
#include "tsim/kernel/kernel.hpp"
#include "tsim/t805/link.hpp"

namespace tsim::sim {

// The private time and events of a copy of a link running a transfer ahead. Events due at the
// current time go to the same queue with the next sequence number: they run after every event
// already due then, as the kernel's ring of current events runs after its heap's.
struct Link::Clock {
    EventQueue queue;
    Picoseconds now;
    std::uint64_t executed = 0;  // events run since the copy started
};

// A transfer worked out ahead: the copy of the link that ran it, and what the real link does
// with it at the last acknowledge or when the other direction disturbs it.
struct Link::Ahead {
    explicit Ahead(const Link& real) : copy(new Link(real, clock)) {}

    Clock clock;
    std::unique_ptr<Link> copy;
    bool active = false;
    int sender = 0;           // the side whose output was worked out
    Picoseconds started;      // when: the sender had just recognised an acknowledge
    std::uint64_t events = 0; // per-byte events from then to the last acknowledge, inclusive
    TimerId finish = 0;       // the kernel event at the last acknowledge
};

}  // namespace tsim::sim
