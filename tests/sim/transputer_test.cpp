#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "test_cpu.hpp"
#include "tsim/kernel/channel.hpp"
#include "tsim/t805/cost.hpp"
#include "tsim/kernel/recorder.hpp"
#include "tsim/kernel/par.hpp"
#include "tsim/kernel/task.hpp"
#include "tsim/t805/transputer.hpp"

using namespace tsim::kernel;
using namespace tsim::t805;

namespace {
constexpr Picoseconds cycle = nanoseconds(50);  // 20 MHz

Process busy(Transputer& cpu, std::int64_t cycles, Picoseconds& finished) {
    co_await cpu.compute_cycles(cycles);
    finished = cpu.kernel().now();
}
}  // namespace

TEST_CASE("a cost is turned into cycles by the parameter table, precision and memory placement", "[cpu]") {
    CpuParameters p = test_cpu_parameters();
    Cost c;
    c.fp_mul = 2;
    c.fp_add = 3;
    c.precision = Precision::single_precision;
    CHECK(p.cycles(c) == 2 * 11 + 3 * 6);
    c.precision = Precision::double_precision;
    CHECK(p.cycles(c) == 2 * 18 + 3 * 6);
    // External memory: each word accessed costs (3 + 2 wait states) instead of 1 on-chip cycle.
    Cost loads;
    loads.load_local = 10;
    p.placement = MemoryPlacement::external;
    CHECK(p.cycles(loads) == 10 * (3 + 2 - 1));
    CHECK(p.cycles_to_time(3) == nanoseconds(150));
}

TEST_CASE("two low priority busy processes alternate at timeslice boundaries", "[cpu][scheduler]") {
    Kernel k;
    Recorder rec;
    k.set_recorder(&rec);
    Transputer cpu(k, "T0", test_cpu_parameters());
    Picoseconds end_a, end_b;
    const std::int64_t work = 100'000;  // 5 ms each
    cpu.spawn(busy(cpu, work, end_a), "A");
    cpu.spawn(busy(cpu, work, end_b), "B");
    REQUIRE(k.run().status == RunResult::Status::completed);

    std::vector<const Interval*> slices;
    for (const Interval& i : rec.intervals())
        if (i.track == cpu.track() && i.activity == Activity::compute) slices.push_back(&i);
    REQUIRE(slices.size() >= 8);
    const Picoseconds slice = microseconds(1024);  // 5120 periods of 5 MHz
    const Picoseconds granularity = 100 * cycle;
    const Picoseconds context_switch = 10 * cycle;
    for (std::size_t i = 0; i + 1 < slices.size(); ++i) {
        // Strict alternation A, B, A, B, ...
        CHECK(rec.label(*slices[i]) == (i % 2 == 0 ? "A" : "B"));
        // Every slice but the last of each process ends at the first j/lend (one every 100 cycles
        // of computation) after the 1.024 ms timeslice, counted from dispatch, which includes the
        // context switch: so its computation lasts between slice - switch and slice - switch +
        // granularity. That window is the model's stated tolerance.
        if (i + 2 < slices.size()) {
            const Picoseconds len = slices[i]->end - slices[i]->begin;
            CHECK(len >= slice - context_switch);
            CHECK(len < slice - context_switch + granularity);
        }
    }
    // Neither finishes before the other has had most of its work done: they shared the CPU.
    CHECK(end_a > 2 * (work * cycle) - slice - granularity);
    CHECK(cpu.timeslices() >= 8);
    // The CPU was never idle: total = both computations + one context switch per dispatch.
    CHECK(std::max(end_a, end_b) == 2 * work * cycle + static_cast<std::int64_t>(cpu.dispatches()) * context_switch);
}

namespace {
Process sleeper_then_work(Kernel& k, Transputer& cpu, Picoseconds sleep, std::int64_t cycles, Picoseconds& started,
                          Picoseconds& finished) {
    co_await k.delay(sleep);
    started = k.now();
    co_await cpu.compute_cycles(cycles);
    finished = k.now();
}
}  // namespace

TEST_CASE("a high priority process preempts a low priority one within the preemption latency", "[cpu][scheduler]") {
    Kernel k;
    Transputer cpu(k, "T0", test_cpu_parameters());
    const Picoseconds wake = microseconds(100);
    const std::int64_t low_work = 10'000, high_work = 1'000;
    Picoseconds high_started, high_finished, low_finished;
    cpu.spawn(sleeper_then_work(k, cpu, wake, high_work, high_started, high_finished), "H", Priority::high);
    cpu.spawn(busy(cpu, low_work, low_finished), "L", Priority::low);
    REQUIRE(k.run().status == RunResult::Status::completed);
    const Picoseconds cs = 10 * cycle, latency = 19 * cycle;
    // Hand-derived: H is dispatched first (one switch), starts its 100 us sleep, and L is dispatched
    // (another switch) and computes. H becomes ready at cs + 100 us and runs exactly one preemption
    // latency later.
    CHECK(high_started == cs + wake + latency);
    CHECK(high_finished == cs + wake + latency + high_work * cycle);
    // L kept computing during the latency, lost the CPU for H's work, and paid one more switch to
    // continue: its end is all the work plus three switches.
    CHECK(low_finished == 3 * cs + (low_work + high_work) * cycle);
    CHECK(cpu.preemptions() == 1);
}

namespace {
Process cpu_sender(Transputer& cpu, Channel<int>& c, std::int64_t before, Picoseconds& done) {
    co_await cpu.compute_cycles(before);
    co_await c.out(1);
    done = cpu.kernel().now();
}
Process cpu_receiver(Transputer& cpu, Channel<int>& c, Picoseconds& done) {
    (void)co_await c.in();
    done = cpu.kernel().now();
}
}  // namespace

TEST_CASE("internal channel instructions cost CPU cycles on both sides", "[cpu][channel]") {
    Kernel k;
    Transputer cpu(k, "T0", test_cpu_parameters());
    Channel<int> c{"c"};
    Picoseconds sent, received;
    cpu.spawn(cpu_sender(cpu, c, 1000, sent), "S");
    cpu.spawn(cpu_receiver(cpu, c, received), "R");
    REQUIRE(k.run().status == RunResult::Status::completed);
    const Picoseconds cs = 10 * cycle;
    // S: switch, 1000 cycles... but R is dispatched only when S blocks, so S runs its compute and its
    // out first: R has not arrived, so S pays the waiting cost (20) and blocks at cs + 1020 cycles.
    // R: switch, in completes (19 + 2 * 1 word) and R finishes; S: switch, continues.
    const Picoseconds r_done = cs + 1020 * cycle + cs + 21 * cycle;
    CHECK(received == r_done);
    CHECK(sent == r_done + cs);
}

namespace {
Task<Picoseconds> work_then_report(Transputer& cpu, std::int64_t cycles) {
    co_await cpu.compute_cycles(cycles);
    co_return cpu.kernel().now();
}
Process task_user(Transputer& cpu, Picoseconds& inside, Picoseconds& after) {
    inside = co_await work_then_report(cpu, 400);
    co_await cpu.compute_cycles(100);
    after = cpu.kernel().now();
}
}  // namespace

TEST_CASE("a task spends CPU time as part of the process that awaits it", "[cpu][task]") {
    Kernel k;
    Transputer cpu(k, "T0", test_cpu_parameters());
    Picoseconds inside, after;
    cpu.spawn(task_user(cpu, inside, after), "P");
    REQUIRE(k.run().status == RunResult::Status::completed);
    // One dispatch (10 cycles), then 400 cycles in the task and 100 after it, with no switch between.
    CHECK(inside == (10 + 400) * cycle);
    CHECK(after == (10 + 400 + 100) * cycle);
    CHECK(cpu.dispatches() == 1);
}

namespace {
Process branch(Transputer& cpu, std::int64_t cycles, std::vector<std::string>& log, std::string name) {
    co_await cpu.compute_cycles(cycles);
    log.push_back(name + " @" + std::to_string(cpu.kernel().now() / cycle));
}
Process par_parent(Transputer& cpu, std::vector<std::string>& log) {
    co_await par(branch(cpu, 100, log, "first"), branch(cpu, 200, log, "second"));
    log.push_back("joined @" + std::to_string(cpu.kernel().now() / cycle));
}
}  // namespace

TEST_CASE("a par on a transputer runs its first branch at once and the last endp continues as the parent",
          "[cpu][par]") {
    Kernel k;
    Transputer cpu(k, "T0", test_cpu_parameters());
    std::vector<std::string> log;
    cpu.spawn(par_parent(cpu, log), "P");
    REQUIRE(k.run().status == RunResult::Status::completed);
    // Hand-derived, in cycles: dispatch of P (10), one startp and two endp (12 + 2 * 13), the first
    // branch at once (100); the second branch from the ready queue (switch 10, then 200); the
    // parent continues with no switch.
    CHECK(log == std::vector<std::string>{"first @148", "second @358", "joined @358"});
    CHECK(cpu.dispatches() == 2);
}

namespace {
Process computes(Transputer& cpu, std::int64_t cycles, Picoseconds& finished) {
    co_await cpu.compute_cycles(cycles);
    finished = cpu.kernel().now();
}

Process sleeps_then_computes(Kernel& k, Transputer& cpu, Picoseconds sleep, std::int64_t cycles) {
    co_await k.delay(sleep);
    co_await cpu.compute_cycles(cycles);
}

// A par of one branch, then `after` cycles of the parent's own.
template <class Branch>
Process par_then_compute(Transputer& cpu, Branch branch, std::int64_t after, Picoseconds& finished) {
    co_await par(std::move(branch));
    co_await cpu.compute_cycles(after);
    finished = cpu.kernel().now();
}
}  // namespace

// startp's first branch and the parent after the last endp are not scheduled: the transputer goes
// on with the timeslice running (T805 datasheet, "Processes and concurrency": a process is
// descheduled at a j or lend once it has had its timeslice and another low priority process waits).
TEST_CASE("a par's first branch and the parent after its last endp go on in the timeslice running", "[cpu][par][scheduler]") {
    const Picoseconds slice = microseconds(1024);
    SECTION("the first branch runs on in its parent's slice") {
        // P's branch and then P compute 2000 cycles each, 200 us in all, well inside the slice P was
        // dispatched with, so Q, ready all along, waits: no timeslice, and P ends before Q starts.
        Kernel k;
        Transputer cpu(k, "T0", test_cpu_parameters());
        Picoseconds p_done, q_done, branch_done;
        cpu.spawn(par_then_compute(cpu, computes(cpu, 2000, branch_done), 2000, p_done), "P");
        cpu.spawn(computes(cpu, 2000, q_done), "Q");
        REQUIRE(k.run().status == RunResult::Status::completed);
        CHECK(cpu.timeslices() == 0);
        CHECK(p_done < q_done - 2000 * cycle);
        CHECK(p_done < slice);
    }
    SECTION("the parent goes on in the slice of the branch that ended it") {
        // P's branch sleeps 2 ms, P meanwhile blocked in the par; Q computes 10 ms. At 2 ms Q has
        // had its slice, so at its next j/lend it gives way (timeslice 1) to the branch, dispatched
        // with a new slice; the branch's 100 cycles end the par and P computes 2000 cycles (100 us)
        // inside that slice, so Q waits until P ends: one timeslice in all. Were P to resume with the
        // slice of its own dispatch at 0, expired since 1.024 ms, Q would take the CPU back for a
        // whole slice before P's end.
        Kernel k;
        Transputer cpu(k, "T0", test_cpu_parameters());
        Picoseconds p_done, q_done;
        cpu.spawn(par_then_compute(cpu, sleeps_then_computes(k, cpu, microseconds(2000), 100), 2000, p_done), "P");
        cpu.spawn(computes(cpu, 200'000, q_done), "Q");
        REQUIRE(k.run().status == RunResult::Status::completed);
        CHECK(cpu.timeslices() == 1);
        CHECK(p_done < microseconds(2150));
        CHECK(q_done > p_done);
    }
}

TEST_CASE("a stretch of n cycles lasts n clock periods rounded to the picosecond, at every clock", "[cpu]") {
    // Hand-derived: 20 and 25 MHz have whole periods (50 000 and 40 000 ps); at 30 MHz a period
    // is 33 333.33 ps, so n cycles last round(n * 10^12 / (30 * 10^6)) ps. The large count's
    // product n * 10^12 does not fit 64 bits.
    struct Case {
        std::int64_t clock_hz, cycles, ps;
    };
    const Case cases[] = {{20'000'000, 1, 50'000},        {20'000'000, 123'456, 6'172'800'000},
                          {25'000'000, 7, 280'000},        {25'000'000, 10'000'000'000, 400'000'000'000'000},
                          {30'000'000, 1, 33'333},         {30'000'000, 2, 66'667},
                          {30'000'000, 3, 100'000},        {30'000'000, 10'000'000'001, 333'333'333'366'667}};
    for (const Case& c : cases) {
        CpuParameters p = test_cpu_parameters();
        p.clock_hz = c.clock_hz;
        p.context_switch_cycles = 0;
        Kernel k;
        Transputer cpu(k, "T0", p);
        Picoseconds end;
        cpu.spawn(busy(cpu, c.cycles, end), "A");
        REQUIRE(k.run().status == RunResult::Status::completed);
        CHECK(end == Picoseconds{c.ps});
        CHECK(p.cycles_to_time(c.cycles) == Picoseconds{c.ps});
    }
}
