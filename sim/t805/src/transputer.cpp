#include "tsim/t805/transputer.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tsim::t805 {


void Transputer::Queue::push(kernel::ProcessState* s) noexcept {
    s->ready_next = nullptr;
    if (tail_) {
        tail_->ready_next = s;
    } else {
        head_ = s;
    }
    tail_ = s;
}

kernel::ProcessState* Transputer::Queue::pop() noexcept {
    kernel::ProcessState* s = head_;
    head_ = s->ready_next;
    if (!head_) tail_ = nullptr;
    s->ready_next = nullptr;
    return s;
}

Transputer::Transputer(kernel::Kernel& kernel, std::string name, CpuParameters parameters)
    : kernel_(kernel),
      name_(std::move(name)),
      params_(std::move(parameters)),
      context_switch_(params_.cycles_to_time(params_.context_switch_cycles)),
      preemption_latency_(params_.cycles_to_time(params_.preemption_latency_cycles)),
      granularity_(params_.cycles_to_time(params_.timeslice_granularity_cycles)),
      timeslice_(params_.timeslice()) {
    if (params_.clock_hz <= 0 || params_.clockin_hz <= 0 || params_.word_bytes <= 0)
        throw std::invalid_argument("tsim::t805::Transputer: CPU parameters not loaded (zero clock)");
    if (kernel::Recorder* r = kernel_.recorder()) track_ = r->add_track(kernel::TrackKind::cpu, name_ + " cpu", name_);
    constexpr std::int64_t ps_per_s = 1'000'000'000'000;
    if (ps_per_s % params_.clock_hz == 0) {
        cycle_ps_ = ps_per_s / params_.clock_hz;
        exact_cycles_limit_ = std::numeric_limits<std::int64_t>::max() / cycle_ps_;
    }
    channel_wait_ = time_of(params_.channel_wait_cycles);
}

void Transputer::throw_not_running(const kernel::ProcessState& s) const {
    throw std::logic_error("tsim::t805::Transputer: process '" + s.name + "' used the CPU of " + name_ +
                           " while not running on it");
}

void Transputer::spawn(kernel::Process process, std::string name, kernel::Priority priority, std::uint32_t account) {
    kernel::Process::Handle h = process.release();
    if (!h) throw std::logic_error("tsim::t805::Transputer::spawn: empty process");
    h.promise().cpu = this;
    h.promise().priority = priority;
    h.promise().account = account;
    kernel_.adopt(h, std::move(name), true, name_);
    ready(h.promise());
}

void Transputer::consume(kernel::ProcessState& s, std::int64_t cycles, kernel::Action then, CpuWork work) {
    check_running(s);
    begin_segment(time_of(cycles), then, work);
}

void Transputer::ready(kernel::ProcessState& s) {
    (s.priority == kernel::Priority::high ? high_ : low_).push(&s);
    if (current_ == nullptr) {
        dispatch();
    } else if (s.priority == kernel::Priority::high && current_->priority == kernel::Priority::low && preempt_at_ == never) {
        preempt_at_ = kernel_.now() + preemption_latency_;
        replan();
    } else if (s.priority == kernel::Priority::low && in_segment_) {
        replan();  // a waiting low priority process may make the current one's timeslice matter
    }
}

void Transputer::begin_segment(kernel::Picoseconds length, kernel::Action then, CpuWork work) {
    in_segment_ = true;
    work_ = work;
    segment_start_ = kernel_.now();
    segment_end_ = segment_start_ + length;
    segment_then_ = then;
    replan();
}

void Transputer::close_segment() {
    in_segment_ = false;
    const kernel::Picoseconds now = kernel_.now();
    busy_ += now - segment_start_;
    charge(accounts_, now);
    if (kernel::Recorder* r = kernel_.recorder()) {
        const kernel::Activity a = work_ == CpuWork::overhead ? kernel::Activity::overhead : kernel::Activity::compute;
        if (track_ != kernel::ProcessState::no_track) r->record(track_, a, segment_start_, now, current_->name);
        if (current_->track != kernel::ProcessState::no_track && a == kernel::Activity::compute)
            r->record(current_->track, a, segment_start_, now, name_);
    }
}

void Transputer::charge(std::vector<CpuAccount>& to, kernel::Picoseconds now) const {
    const std::uint32_t a = current_->account;
    if (a >= to.size()) to.resize(a + 1);
    to[a].work[static_cast<std::size_t>(work_)] += now - segment_start_;
}

std::vector<CpuAccount> Transputer::accounts() const {
    std::vector<CpuAccount> out = accounts_;
    if (in_segment_) charge(out, kernel_.now());
    return out;
}

kernel::Picoseconds Transputer::timeslice_point() const noexcept {
    if (!in_segment_ || work_ != CpuWork::compute || current_->priority != kernel::Priority::low || low_.empty())
        return never;
    const kernel::Picoseconds due = std::max(current_->slice_end, segment_start_);
    kernel::Picoseconds t = due;
    if (granularity_ > kernel::Picoseconds::zero()) {
        // The first j/lend of this stretch of computation at or after the end of the slice.
        const std::int64_t k = std::max<std::int64_t>(1, ((due - segment_start_) + granularity_ - kernel::Picoseconds{1}) / granularity_);
        t = segment_start_ + granularity_ * k;
    }
    return t < segment_end_ ? t : never;
}

void Transputer::replan() {
    kernel::Picoseconds t = in_segment_ ? segment_end_ : never;
    t = std::min({t, preempt_at_, timeslice_point()});
    // A preemption can fall due while the CPU is handed from process to process without a
    // dispatch (par's continue_as): it then happens now, not in the past.
    if (t != never) t = std::max(t, kernel_.now());
    if (t != never && t != next_event_) {
        next_event_ = t;
        kernel_.schedule(t, kernel::Action::call<&Transputer::on_event>(*this));
    }
}

void Transputer::on_event() {
    const kernel::Picoseconds now = kernel_.now();
    if (now != next_event_) return;  // superseded by a later plan
    next_event_ = never;
    if (in_segment_ && segment_end_ <= now) {
        finish_segment();
    } else if (preempt_at_ <= now) {
        preempt();
    } else if (timeslice_point() <= now) {
        timeslice();
    }
    replan();
}

std::coroutine_handle<> Transputer::continue_as(kernel::ProcessState& from, kernel::ProcessState& to) {
    if (current_ != &from || in_segment_)
        throw std::logic_error("tsim::t805::Transputer: '" + from.name + "' handed over the CPU of " + name_ +
                               " while not running on it");
    if (to.track != kernel::ProcessState::no_track) kernel_.record_wait_end(to);
    // No process is scheduled here: the transputer goes on executing, only as another process
    // (startp's first branch, or the parent after the last endp), so the timeslice running is the
    // one that goes on. A parent that was blocked in its par would otherwise resume with the slice
    // of its last dispatch, long expired, and be descheduled at its first j or lend.
    to.slice_end = from.slice_end;
    current_ = &to;
    return to.suspended;
}

void Transputer::after_running() {
    if (!in_segment_ && current_ != nullptr) {
        current_ = nullptr;
        dispatch();
    }
}

void Transputer::finish_segment() {
    close_segment();
    segment_then_();
    after_running();
}

void Transputer::preempt() {
    preempt_at_ = never;
    kernel::ProcessState* low = current_;
    close_segment();
    // The rest of the interrupted stretch runs when the low priority process continues; an
    // unfinished context switch is simply charged again then.
    if (work_ != CpuWork::overhead) {
        low->saved_then = segment_then_;
        low->saved_remaining = segment_end_ - kernel_.now();
        low->saved_kind = static_cast<std::uint32_t>(work_);
    }
    interrupted_ = low;
    ++preemptions_;
    // The latency covered the switch: the high priority process starts at once.
    current_ = high_.pop();
    start_current();
    after_running();
}

void Transputer::timeslice() {
    kernel::ProcessState* s = current_;
    close_segment();
    s->saved_then = segment_then_;
    s->saved_remaining = segment_end_ - kernel_.now();
    s->saved_kind = static_cast<std::uint32_t>(work_);
    ++timeslices_;
    low_.push(s);
    current_ = nullptr;
    dispatch();
}

void Transputer::dispatch() {
    preempt_at_ = never;
    kernel::ProcessState* s;
    if (!high_.empty()) {
        s = high_.pop();
    } else if (interrupted_) {
        s = std::exchange(interrupted_, nullptr);
    } else if (!low_.empty()) {
        s = low_.pop();
        s->slice_end = kernel_.now() + timeslice_;
    } else {
        return;  // idle
    }
    current_ = s;
    ++dispatches_;
    begin_segment(context_switch_, kernel::Action::call<&Transputer::start_current>(*this), CpuWork::overhead);
}

void Transputer::start_current() {
    kernel::ProcessState* s = current_;
    if (s->saved_then.fn) {
        const kernel::Action then = std::exchange(s->saved_then, kernel::Action{});
        begin_segment(s->saved_remaining, then, static_cast<CpuWork>(s->saved_kind));
    } else {
        s->suspended.resume();
    }
}

}  // namespace tsim::t805
