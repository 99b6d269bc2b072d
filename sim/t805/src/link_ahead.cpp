// LinkModel::per_message: a transfer that nothing else can disturb, worked out ahead.
//
// When the sender has recognised an acknowledge and has bytes left, and the receiver is waiting
// for exactly those bytes while the other direction is idle and no packet or event of the link is
// pending, the rest of the transfer depends on nothing outside the link. A private copy of the
// link then runs the same per-byte code (link.cpp) on a private queue, up to the receiver's
// acknowledge of the last byte: the moment the per-byte model schedules the two completions (the
// sender's recognition of that acknowledge, the receiver's storing of the byte). One kernel event
// at that moment takes the copy's state and schedules the completions in the order the copy did,
// so the kernel sees the completions at the per-byte times and scheduled at the per-byte moment.
// The only thing that can disturb such a transfer is an output from the receiving end (its
// packets would share the wires): that output first brings the per-byte state up to now from the
// copy and schedules its pending events in the kernel, and the transfer goes on per byte.
// The events the copy ran are added to the kernel's count, so a report's event count is the
// per-byte model's too.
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

// Runs the copy's next event; false if there is none.
bool step(EventQueue& queue, Picoseconds& now, std::uint64_t& executed) {
    if (queue.empty()) return false;
    const EventQueue::Event e = queue.pop();
    now = e.at();
    ++executed;
    e.action();
    return true;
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
    h.clock.queue.clear();
    h.clock.now = at;
    h.clock.executed = 0;
    copy.ends_[static_cast<std::size_t>(sender)].fetch_next();
}

bool Link::run_ahead(int sender) {
    if (timing_.model != LinkModel::per_message || clock_) return false;
    const End& out = ends_[static_cast<std::size_t>(sender)];
    const End& in = ends_[static_cast<std::size_t>(1 - sender)];
    if (in.output_busy() || in.in_unacked_ != out.out_remaining_ || in.byte_waiting_ || in.room_event_ ||
        in.in_completing_)
        return false;
    for (const Wire& w : wires_)
        if (w.data_pending_ || w.ack_pending_ || w.free_event_) return false;
    if (!ahead_) ahead_ = std::make_unique<Ahead>(*this);
    Ahead& h = *ahead_;
    start_copy(sender, now());
    const End& copy_in = h.copy->ends_[static_cast<std::size_t>(1 - sender)];
    while (!copy_in.in_completing_)
        if (!step(h.clock.queue, h.clock.now, h.clock.executed)) return false;
    // Left: the two completions, nothing else (else the per-byte model goes on as usual).
    if (h.clock.queue.size() != 2) return false;
    h.active = true;
    h.sender = sender;
    h.started = now();
    h.events = h.clock.executed;
    h.finish = kernel_.start_timer(h.clock.now, Action::call<&Link::finish_ahead>(*this));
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
    std::vector<EventQueue::Event> pending;
    while (!h.clock.queue.empty()) pending.push_back(h.clock.queue.pop());
    std::sort(pending.begin(), pending.end(),
              [](const EventQueue::Event& a, const EventQueue::Event& b) { return a.sequence() < b.sequence(); });
    for (const EventQueue::Event& e : pending) {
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
        kernel_.schedule(e.at(), a);
    }
}

void Link::finish_ahead() {
    Ahead& h = *ahead_;
    h.active = false;
    take_transfer_state(h.sender);
    schedule_copy_events();
    // This one event stood for the per-byte events from the start to the last acknowledge.
    kernel_.count_model_events(static_cast<std::int64_t>(h.events) - 1);
}

void Link::materialise_ahead() {
    Ahead& h = *ahead_;
    h.active = false;
    kernel_.cancel_timer(h.finish);
    // The real link's state of the transfer has not changed since it started: run the copy again
    // from there up to now (events due now included: they only touch this transfer's engines and
    // wires, which the new output reaches only after its fetch).
    start_copy(h.sender, h.started);
    const Picoseconds t = kernel_.now();
    while (!h.clock.queue.empty() && h.clock.queue.top().at() <= t) step(h.clock.queue, h.clock.now, h.clock.executed);
    take_transfer_state(h.sender);
    schedule_copy_events();
    // The copy's events ran in the per-byte model; the cancelled finish will run as an event it
    // did not have.
    kernel_.count_model_events(static_cast<std::int64_t>(h.clock.executed) - 1);
}

}  // namespace tsim::sim
