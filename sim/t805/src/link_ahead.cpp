// LinkModel::per_message: a transfer that nothing else can disturb, worked out ahead
// (sim/README.md, "Simulating it: per byte or per message").
//
// When the sender has recognised an acknowledge and has bytes left, and the receiver is waiting
// for exactly those bytes while the other direction is idle and no packet or event of the link is
// pending, the rest of the transfer depends on nothing outside the link: one chain of events, each
// scheduling the next (a byte fetched, its data packet started, perhaps after the wire is free,
// identified by the receiver, acknowledged, perhaps after its buffer is free, the acknowledge
// recognised, the next byte fetched). run_ahead follows that chain by the rules of link.cpp with
// the same parameters, without events, up to the receiver's acknowledge of the last byte: the
// moment at which the per-byte model schedules the two completions (the sender's recognition of
// that acknowledge, the receiver's storing of the byte). The kernel runs the chain's last events
// (Plan::tail), each scheduling the next; the last takes the worked-out state and schedules the
// completions in the per-byte order at the per-byte times.
// The only thing that can disturb such a transfer is an output from the receiving end (its packets
// would share the wires): at its first fetch the transfer is replayed per byte up to now on a
// private copy of the link (the very code of link.cpp, on a private queue), the link takes the
// copy's state and its pending events go into the kernel; the transfer goes on per byte.
// The events the per-byte model would have run are added to the kernel's count, so a report's
// event count is the per-byte model's too. What is not the per-byte model's is the order of
// same-picosecond events of two transfers in step on different links (sim/README.md), which is
// why per_message is not the default.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "link_ahead.hpp"

namespace tsim::sim {

namespace {

// A completion never runs in a copy (the copy stops before it): it would wake a real process.
void completion_in_copy(void*) {
    throw std::logic_error("tsim::sim::Link: a completion ran in a copy working a transfer out ahead");
}

}  // namespace

Link::Link(const Link& real, Clock& clock)
    : kernel_(real.kernel_), timing_(real.timing_), latency_(real.latency_), clock_(&clock) {
    for (int side = 0; side < 2; ++side) {
        wires_[static_cast<std::size_t>(side)].link_ = this;
        wires_[static_cast<std::size_t>(side)].from_ = side;
        ends_[static_cast<std::size_t>(side)].link_ = this;
        ends_[static_cast<std::size_t>(side)].side_ = side;
    }
}

bool Link::ahead_of(int side) const noexcept { return ahead_ && ahead_->active && ahead_->sender == side; }

// The copy starts from the real link's state at `at`, with the sender's next fetch due: what
// End::on_ack_recognised schedules when bytes are left.
void Link::start_copy(int sender, Picoseconds at) {
    Ahead& h = *ahead_;
    Link& copy = *h.copy;
    for (std::size_t side = 0; side < 2; ++side) {
        copy.wires_[side] = wires_[side];
        copy.wires_[side].link_ = &copy;
        copy.ends_[side] = ends_[side];
        copy.ends_[side].link_ = &copy;
        copy.ends_[side].out_done_ = copy.ends_[side].in_done_ = Action{completion_in_copy, nullptr};
        copy.ends_[side].recording_ = false;
    }
    h.clock.pending.clear();
    h.clock.now = at;
    h.clock.executed = 0;
    h.clock.next_sequence = 0;
    copy.ends_[static_cast<std::size_t>(sender)].fetch_next();
}

// The rest of the transfer is then one chain of events, each scheduling the next; it is followed
// here by the rules of link.cpp (each step names the code it follows), without events. Where the
// chain leaves what these steps cover (an acknowledge finding its wire busy), the per-byte model
// goes on.
bool Link::run_ahead(int sender) {
    if (timing_.model != LinkModel::per_message || clock_ || (ahead_ && ahead_->active)) return false;
    const End& out = ends_[static_cast<std::size_t>(sender)];
    const End& in = ends_[static_cast<std::size_t>(1 - sender)];
    if (in.output_busy() || in.in_unacked_ != out.out_remaining_ || in.byte_waiting_ || in.room_event_ ||
        in.in_completing_)
        return false;
    for (const Wire& w : wires_)
        if (w.data_pending_ || w.ack_pending_ || w.free_event_) return false;
    link_ahead::Plan p;
    p.bytes = out.out_remaining_;
    const auto event_at = [&p](Picoseconds t) {  // one more event of the chain, at t
        p.tail[p.events % link_ahead::Plan::tail_length] = t;
        ++p.events;
    };
    Picoseconds recognised = now();
    Picoseconds data_free = wires_[static_cast<std::size_t>(sender)].busy_until_;
    Picoseconds ack_free = wires_[static_cast<std::size_t>(1 - sender)].busy_until_;
    Picoseconds room = in.room_at_;
    for (std::size_t byte = 1;; ++byte) {
        const Picoseconds fetched = recognised + out.byte_time_;  // End::fetch_next
        event_at(fetched);                                        // End::on_byte_fetched
        Picoseconds start = fetched;
        if (fetched < data_free) {  // Wire::try_start: busy; Wire::on_free when it is free
            start = data_free;
            event_at(start);
        }
        data_free = start + timing_.data_packet;  // Link::start_data
        p.last_byte_end = start + latency_ + timing_.data_packet;
        const Picoseconds identified = start + latency_ + timing_.ack_start;
        event_at(identified);  // End::on_data_identified
        Picoseconds ack = identified;
        if (identified < room) {  // End::try_ack: no room yet; End::on_room when there is
            ack = room;
            event_at(room);
        }
        if (ack < ack_free) return false;
        p.last_ack = ack;
        ack_free = ack + timing_.ack_packet;  // Link::start_ack
        recognised = ack + latency_ + timing_.ack_packet + timing_.ack_recognition;
        room = std::max(ack, p.last_byte_end) + in.byte_time_;  // End::try_ack
        if (byte == p.bytes) break;
        event_at(recognised);  // End::on_ack_recognised with bytes left
    }
    // The tail in time order: the last min(events, tail_length) events of the chain.
    p.tail_size = std::min<std::size_t>(p.events, link_ahead::Plan::tail_length);
    std::array<Picoseconds, link_ahead::Plan::tail_length> ordered{};
    for (std::size_t i = 0; i < p.tail_size; ++i)
        ordered[i] = p.tail[(p.events - p.tail_size + i) % link_ahead::Plan::tail_length];
    p.tail = ordered;
    p.output_done = recognised;
    p.input_done = room;
    p.data_wire_free = data_free;
    p.ack_wire_free = ack_free;
    if (!ahead_) ahead_ = std::make_unique<Ahead>(*this);
    Ahead& h = *ahead_;
    h.plan = p;
    h.active = true;
    h.sender = sender;
    h.started = now();
    h.stage = 0;
    h.finish = kernel_.start_timer(p.tail[0], Action::call<&Link::finish_ahead>(*this));
    return true;
}

// Takes the state of the transfer from the copy: both wires, the sender's output engine, the
// receiver's input engine (not the completions, not the engines of the other direction, which
// the real link may have used meanwhile: an input posted at the sender).
void Link::take_transfer_state(int sender) {
    const Link& copy = *ahead_->copy;
    for (std::size_t side = 0; side < 2; ++side) {
        Wire& w = wires_[side];
        const Wire& c = copy.wires_[side];
        w.busy_until_ = c.busy_until_;
        w.data_pending_ = c.data_pending_;
        w.ack_pending_ = c.ack_pending_;
        w.free_event_ = c.free_event_;
        w.data_packets_ = c.data_packets_;
        w.ack_packets_ = c.ack_packets_;
    }
    ends_[static_cast<std::size_t>(sender)].out_remaining_ = copy.ends_[static_cast<std::size_t>(sender)].out_remaining_;
    End& in = ends_[static_cast<std::size_t>(1 - sender)];
    const End& c = copy.ends_[static_cast<std::size_t>(1 - sender)];
    in.in_unacked_ = c.in_unacked_;
    in.in_completing_ = c.in_completing_;
    in.byte_waiting_ = c.byte_waiting_;
    in.waiting_byte_end_ = c.waiting_byte_end_;
    in.room_at_ = c.room_at_;
    in.room_event_ = c.room_event_;
}

// Schedules the copy's pending events in the kernel, in the order the copy scheduled them, each
// on the real wire or end.
void Link::schedule_copy_events() {
    Ahead& h = *ahead_;
    std::vector<Clock::Pending> pending = h.clock.pending;
    h.clock.pending.clear();
    std::sort(pending.begin(), pending.end(),
              [](const Clock::Pending& a, const Clock::Pending& b) { return a.sequence < b.sequence; });
    for (const Clock::Pending& e : pending) {
        Action a = e.action;
        bool found = false;
        for (std::size_t side = 0; side < 2; ++side) {
            if (a.context == static_cast<const void*>(&h.copy->wires_[side])) {
                a.context = &wires_[side];
                found = true;
            } else if (a.context == static_cast<const void*>(&h.copy->ends_[side])) {
                a.context = &ends_[side];
                found = true;
            }
        }
        if (!found) throw std::logic_error("tsim::sim::Link: an event of a copy that is not on its wires or ends");
        kernel_.schedule(e.at, a);
    }
}

// One event of the tail; the last one, at the last acknowledge, finishes the transfer.
void Link::finish_ahead() {
    Ahead& h = *ahead_;
    const link_ahead::Plan& p = h.plan;
    if (++h.stage < p.tail_size) {
        h.finish = kernel_.start_timer(p.tail[h.stage], Action::call<&Link::finish_ahead>(*this));
        return;
    }
    h.active = false;
    // The state after the last acknowledge, as Link::start_data, Link::start_ack and End::try_ack
    // leave it.
    Wire& data_wire = wires_[static_cast<std::size_t>(h.sender)];
    data_wire.busy_until_ = p.data_wire_free;
    data_wire.data_packets_ += p.bytes;
    Wire& ack_wire = wires_[static_cast<std::size_t>(1 - h.sender)];
    ack_wire.busy_until_ = p.ack_wire_free;
    ack_wire.ack_packets_ += p.bytes;
    End& out = ends_[static_cast<std::size_t>(h.sender)];
    out.out_remaining_ = 1;
    End& in = ends_[static_cast<std::size_t>(1 - h.sender)];
    in.in_unacked_ = 0;
    in.in_completing_ = true;
    in.waiting_byte_end_ = p.last_byte_end;
    in.room_at_ = p.input_done;
    // The completions, in the order End::try_ack schedules them.
    kernel_.schedule(p.output_done, Action::call<&End::on_ack_recognised>(out));
    kernel_.schedule(p.input_done, Action::call<&End::on_last_byte_stored>(in));
    // The tail's events stood for the per-byte events from the plan to the last acknowledge.
    kernel_.count_model_events(static_cast<std::int64_t>(p.events - p.tail_size));
}

// Called twice. First from the receiving end's start_output, before it takes effect: its first
// packet can reach a wire only once its first byte is fetched; if that comes after the transfer's
// last acknowledge, nothing is disturbed, otherwise the finish is called off. Then from that
// fetch (End::on_byte_fetched), before the packet is requested: the copy replays the transfer per
// byte from its start up to now, the events due now among them only if they were scheduled before
// the output started (the fetch itself was scheduled then, so the per-byte model runs those before
// it and the later ones after it); the real link takes the copy's state and its pending events,
// and the transfer goes on per byte.
void Link::materialise_ahead() {
    Ahead& h = *ahead_;
    if (!h.disturbed) {
        const End& other = ends_[static_cast<std::size_t>(1 - h.sender)];
        if (now() + other.message_time_ + other.byte_time_ > h.plan.last_ack) return;
        h.disturbed = true;
        h.disturbed_at = now();
        kernel_.cancel_timer(h.finish);
        return;
    }
    h.active = false;
    h.disturbed = false;
    start_copy(h.sender, h.started);
    const Picoseconds t = now();
    while (!h.clock.pending.empty()) {
        const Clock::Pending& next = *h.clock.earliest();
        if (next.at > t || (next.at == t && next.scheduled >= h.disturbed_at)) break;
        h.clock.step();
    }
    take_transfer_state(h.sender);
    schedule_copy_events();
    // The copy's events ran in the per-byte model; the tail's events that ran, and the called-off
    // one, which will still run, did not.
    kernel_.count_model_events(static_cast<std::int64_t>(h.clock.executed) - static_cast<std::int64_t>(h.stage + 1));
}

}  // namespace tsim::sim
