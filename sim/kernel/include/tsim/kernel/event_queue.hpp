#pragma once
// The pending events, ordered by time and then by the order they were scheduled in. The second key
// makes every run reproducible to the byte: two events at the same picosecond always run in the
// order the model asked for them. Keys are unique (every push takes the next sequence number), so
// the order in which events come out does not depend on how the heap is laid out.
//
// A binary min-heap, inline because it is the kernel's hottest code (a whole `tsim run` spends
// about 40% of its time here with std::push_heap-like code, for a heap of about 20 events): the
// time and the sequence number form one 128-bit key compared in one go, and pop() takes the
// smaller child of each level without a branch and moves the hole to a leaf before placing the
// last element (Floyd's method: the last element nearly always belongs near the bottom), so
// its loop has no branch that depends on the data.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tsim/kernel/action.hpp"
#include "tsim/kernel/time.hpp"

namespace tsim::sim {

class EventQueue {
public:
    // (time << 64) | sequence: times are never negative, so unsigned order is (time, sequence) order.
    using Key = unsigned __int128;

    struct Event {
        Key key;
        Action action;
        Picoseconds at() const noexcept { return Picoseconds{static_cast<std::int64_t>(key >> 64)}; }
    };

    bool empty() const noexcept { return heap_.empty(); }
    std::size_t size() const noexcept { return heap_.size(); }
    const Event& top() const noexcept { return heap_.front(); }

    void push(Picoseconds at, Action action) {
        const Event e{(static_cast<Key>(static_cast<std::uint64_t>(at.count())) << 64) | next_sequence_++, action};
        std::size_t i = heap_.size();
        heap_.push_back(e);
        while (i > 0) {
            const std::size_t parent = (i - 1) / 2;
            if (!(e.key < heap_[parent].key)) break;
            heap_[i] = heap_[parent];
            i = parent;
        }
        heap_[i] = e;
    }

    // Removes and returns the earliest event; the queue must not be empty.
    Event pop() {
        const Event result = heap_.front();
        // After the removal the heap holds n events; slot n still holds the last one, so reading
        // heap_[c + 1] below stays inside the vector even when c + 1 == n.
        const std::size_t n = heap_.size() - 1;
        const Event last = heap_[n];
        std::size_t i = 0;
        for (std::size_t c = 1; c < n; c = 2 * i + 1) {
            c += static_cast<std::size_t>((c + 1 < n) & (heap_[c + 1].key < heap_[c].key));
            heap_[i] = heap_[c];
            i = c;
        }
        while (i > 0) {
            const std::size_t parent = (i - 1) / 2;
            if (!(last.key < heap_[parent].key)) break;
            heap_[i] = heap_[parent];
            i = parent;
        }
        heap_[i] = last;
        heap_.pop_back();
        return result;
    }

private:
    std::vector<Event> heap_;
    std::uint64_t next_sequence_ = 0;
};

}  // namespace tsim::sim
