// LinkModel::per_message against LinkModel::per_byte on one link: the same completion times, the
// same order of completions, the same wire packet counts and the same kernel event count, for
// transfers worked out ahead (one direction, receiver waiting), transfers that are not (receiver
// late), and transfers disturbed by the other direction at every offset (sim/README.md, "Link
// model"). The per-byte model is the reference; its own timings are checked by hand in
// link_test.cpp.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "tsim/kernel/kernel.hpp"
#include "tsim/t805/link.hpp"
#include "tsim/t805/link_channel.hpp"

using namespace tsim::sim;

namespace {

// The shipped set (configs/hardware/link.json) written out, so that its sub-bit-time values
// (5.2 and 1.4 bit times) are exercised.
LinkParameters parameters(LinkModel model) {
    LinkParameters p;
    p.speeds_mbit_s = {5, 10, 20};
    p.data_packet_bits = 11;
    p.ack_packet_bits = 2;
    p.ack_start_bits = 5.2;
    p.ack_recognition_bits = 1.4;
    p.engine_byte_time = nanoseconds(140);
    p.cpu_setup_cycles = 19;
    p.model = model;
    return p;
}

// What one direction does: `messages` messages of `bytes` bytes, the sender starting each
// `send_gap` after the previous one finished, the receiver posting each `receive_gap` after its
// previous input finished (the first ones at send_start and receive_start).
struct Traffic {
    std::size_t bytes = 1;
    int messages = 1;
    Picoseconds send_start, receive_start, send_gap, receive_gap;
};

// A host adapter's end (host.json's parts: 2125 ns a byte, 30 us a message).
struct Setup {
    int speed = 20;
    Picoseconds latency;  // C004s on the route
    bool host_end = false;  // side `host_side` is the host adapter
    int host_side = 1;
    Traffic forward;        // side 0 -> side 1
    Traffic backward;       // side 1 -> side 0 (messages = 0: none)
};

struct Outcome {
    std::vector<std::string> log;  // "<time> <what>" in the order the completions ran
    std::uint64_t events = 0;
    std::uint64_t packets[4] = {};
    bool operator==(const Outcome&) const = default;
};

Process send(Kernel& k, LinkChannel<int>& ch, const Traffic& t, std::vector<std::string>& log, std::string name) {
    co_await k.delay(t.send_start);
    for (int m = 0; m < t.messages; ++m) {
        if (m > 0) co_await k.delay(t.send_gap);
        co_await ch.out(m);
        log.push_back(std::to_string(k.now().count()) + " " + name + " sent " + std::to_string(m));
    }
}

Process receive(Kernel& k, LinkChannel<int>& ch, const Traffic& t, std::vector<std::string>& log, std::string name) {
    co_await k.delay(t.receive_start);
    for (int m = 0; m < t.messages; ++m) {
        if (m > 0) co_await k.delay(t.receive_gap);
        const int v = co_await ch.in();
        log.push_back(std::to_string(k.now().count()) + " " + name + " received " + std::to_string(v));
    }
}

Outcome run(LinkModel model, const Setup& s) {
    const LinkParameters p = parameters(model);
    Kernel k;
    Link link(k, LinkTiming::at(p, p.speed(s.speed).value()), s.latency);
    if (s.host_end) {
        link.end(s.host_side).set_byte_time(nanoseconds(2125));
        link.end(s.host_side).set_message_time(microseconds(30));
    }
    Outcome o;
    LinkChannel<int> forward(link, 0, s.forward.bytes, "0->1");
    LinkChannel<int> backward(link, 1, s.backward.bytes, "1->0");
    k.spawn(send(k, forward, s.forward, o.log, "0->1"), "s0");
    k.spawn(receive(k, forward, s.forward, o.log, "0->1"), "r1");
    if (s.backward.messages > 0) {
        k.spawn(send(k, backward, s.backward, o.log, "1->0"), "s1");
        k.spawn(receive(k, backward, s.backward, o.log, "1->0"), "r0");
    }
    const RunResult r = k.run();
    REQUIRE(r.status == RunResult::Status::completed);
    o.events = r.events;
    o.packets[0] = link.wire(0).data_packets();
    o.packets[1] = link.wire(0).ack_packets();
    o.packets[2] = link.wire(1).data_packets();
    o.packets[3] = link.wire(1).ack_packets();
    return o;
}

void check_same(const Setup& s) {
    const Outcome per_byte = run(LinkModel::per_byte, s);
    const Outcome per_message = run(LinkModel::per_message, s);
    REQUIRE(per_byte.log.size() == static_cast<std::size_t>(2 * (s.forward.messages + s.backward.messages)));
    CHECK(per_message.log == per_byte.log);
    CHECK(per_message.events == per_byte.events);
    CHECK(per_message.packets[0] == per_byte.packets[0]);
    CHECK(per_message.packets[1] == per_byte.packets[1]);
    CHECK(per_message.packets[2] == per_byte.packets[2]);
    CHECK(per_message.packets[3] == per_byte.packets[3]);
}

}  // namespace

TEST_CASE("a message of n bytes one way completes at the per-byte model's times and events", "[link][link_model]") {
    for (const int speed : {5, 10, 20})
        for (const std::int64_t latency_ps : {0, 90'000, 270'000})  // none, one, three C004s at 20 Mbit/s
            for (const std::size_t bytes : {1u, 2u, 3u, 24u, 132u})
                for (const std::int64_t input_ns : {0, 300, 5'000}) {  // receiver waiting, just late, late
                    Setup s;
                    s.speed = speed;
                    s.latency = Picoseconds{latency_ps};
                    s.forward = Traffic{bytes, 3, Picoseconds::zero(), nanoseconds(input_ns), nanoseconds(700), Picoseconds::zero()};
                    s.backward.messages = 0;
                    INFO("speed " << speed << " latency " << latency_ps << " ps, " << bytes << " bytes, input at " << input_ns << " ns");
                    check_same(s);
                }
}

TEST_CASE("a message to or from the host adapter's end completes at the per-byte model's times", "[link][link_model]") {
    for (const std::size_t bytes : {1u, 24u, 72u}) {
        Setup s;
        s.host_end = true;
        s.forward = Traffic{bytes, 4, Picoseconds::zero(), Picoseconds::zero(), microseconds(3), microseconds(1)};
        s.backward = Traffic{bytes, 4, microseconds(400), microseconds(400), microseconds(2), Picoseconds::zero()};
        INFO(bytes << " bytes");
        check_same(s);
    }
}

TEST_CASE("the host adapter sending while the transputer answers stays exact at any offset", "[link][link_model]") {
    // Side 0 is the host: its messages take 30 us plus 2125 ns a byte at its end; the transputer
    // answers with its own messages from every 50 ns through the host's transfer.
    for (std::int64_t offset_ns = 0; offset_ns <= 120'000; offset_ns += 50) {
        Setup s;
        s.host_end = true;
        s.host_side = 0;
        s.forward = Traffic{24, 3, Picoseconds::zero(), Picoseconds::zero(), Picoseconds::zero(), nanoseconds(200)};
        s.backward = Traffic{24, 2, nanoseconds(offset_ns), Picoseconds::zero(), nanoseconds(100), Picoseconds::zero()};
        INFO("transputer answering from " << offset_ns << " ns");
        check_same(s);
    }
}

TEST_CASE("both directions at once fall back to per byte at any offset and stay exact", "[link][link_model]") {
    // The other direction's output starts at every 10 ns step through a 24-byte transfer (about
    // 14 us at 20 Mbit/s) and beyond it, so it meets the transfer worked out ahead before its
    // first byte, between any two events of it, at its last acknowledge and after it.
    for (const bool host : {false, true})
        for (std::int64_t offset_ns = 0; offset_ns <= 16'000; offset_ns += host ? 170 : 10) {
            Setup s;
            s.host_end = host;
            s.latency = host ? Picoseconds::zero() : Picoseconds{90'000};
            s.forward = Traffic{24, 2, Picoseconds::zero(), Picoseconds::zero(), nanoseconds(500), Picoseconds::zero()};
            s.backward = Traffic{12, 2, nanoseconds(offset_ns), Picoseconds::zero(), Picoseconds::zero(), nanoseconds(300)};
            INFO((host ? "host end, " : "") << "other direction from " << offset_ns << " ns");
            check_same(s);
        }
}
