#pragma once
// What one simulated variant measured: the steady-state period and latency, the component times
// of the paper's formulas (each the fastest steady-state instance, i.e. undisturbed by sharing or
// waiting), the formula evaluated with them and the difference broken down on the critical
// processor, utilisations, and the torques the host received. Every time comes out of simulated
// events (task and channel timestamps, the recorder's CPU and link intervals).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tsim/kernel/recorder.hpp"
#include "tsim/kernel/time.hpp"
#include "tsim/formats/feeding.hpp"
#include "tsim/formats/mapping.hpp"

namespace tsim::runner {

// Component times per joint (index 0 is joint 1); nullopt where the message does not exist
// (F_N -> F_{N+1}) or was never measured in the steady window.
struct ComponentTimes {
    std::vector<kernel::Picoseconds> forward;                          // t(F_i)
    std::vector<kernel::Picoseconds> backward;                         // t(B_i)
    std::vector<std::optional<kernel::Picoseconds>> forward_to_forward;        // t(F_i -> F_{i+1})
    std::vector<std::optional<kernel::Picoseconds>> forward_to_backward;       // t(F_i -> B_i)
    std::vector<std::optional<kernel::Picoseconds>> backward_to_backward;      // t(B_{i+1} -> B_i), at i
    std::vector<std::optional<kernel::Picoseconds>> next_forward_to_backward;  // t(F_{i+1} -> B_i), at i
    std::vector<std::optional<kernel::Picoseconds>> host_to_forward;           // t(host -> F_i)
    std::vector<std::optional<kernel::Picoseconds>> backward_to_host;          // t(B_i -> host)
};

// period - formula on the critical processor, per sample of the steady window; the terms sum to it.
struct Breakdown {
    std::string processor;
    kernel::Picoseconds cpu_sharing;          // compute of tasks the formula does not count on that CPU
    kernel::Picoseconds channel_instructions; // the tasks' in/out/par/alt instructions and link set-up
    kernel::Picoseconds forwarding;           // routing processes (multiplexers, forwarders, buffers)
    kernel::Picoseconds io;                   // input/output: buffers of host messages, sources and sinks
    kernel::Picoseconds scheduling;           // context switches
    kernel::Picoseconds waiting;              // idle CPU beyond the formula's transfer term
};

// A CPU's busy fraction of the steady window, or a link wire's (one direction: its data packets
// and the other direction's acknowledges) occupied fraction of the whole run.
struct UnitUse {
    std::string name;
    double utilisation = 0;
};

// Start-up, the phase in which the pipelines fill: the time from the first q leaving its source to
// the first sample's last tau arriving, and how many samples pass before the samples repeat
// with a cycle of `cycle` samples: each interval between successive samples' last tau and each
// latency within settle_tolerance of the period of the one a cycle earlier (settling.hpp;
// nullopt: no cycle the steady window holds twice), with the time from the first q that happens.
inline constexpr double settle_tolerance = 0.01;
struct Startup {
    kernel::Picoseconds first_tau;
    std::optional<std::size_t> samples_to_settle;
    std::optional<std::size_t> cycle;
    std::optional<kernel::Picoseconds> settled_at;
};

struct VariantRun {
    formats::Variant variant = formats::Variant::sequential;
    formats::Feeding feeding = formats::Feeding::host_fed;
    formats::Buffering buffering = formats::Buffering::single;
    std::string platform;
    // The C004 connections made for the mapping on a platform with "c004": "auto"
    // (crossbar_assignment.hpp), "a.T0.3-a.T2.0"; empty where the platform's are used as written.
    std::vector<std::string> c004_connections;
    std::size_t processors = 0;  // processors that run at least one F or B task
    std::size_t samples = 0;
    std::size_t window_begin = 0;  // first sample of the steady window
    std::size_t window_end = 0;    // one past its last (the last samples are the drain)
    kernel::Picoseconds period;       // steady state, per sample
    kernel::Picoseconds bound;        // a lower bound on the period of this placement (period_bound.hpp)
    kernel::Picoseconds latency;      // the first q of sample t leaving the host (or a source) -> its last tau arriving
    kernel::Picoseconds first_sample; // the same for sample 0 (start-up: the pipelines are empty)
    Startup startup;
    kernel::Picoseconds end_time;
    std::uint64_t events = 0;
    ComponentTimes components;
    // The formula the period is held against: the paper's for the variant, single-buffered; with
    // double buffering the prediction version's transfer overlaps the compute, so its
    // t(F_i) + t(F_i -> F_{i+1}) becomes max(t(F_i), t(F_i -> F_{i+1})) (the other versions' formulas
    // have no transfer term). paper_formula is always the paper's sum.
    kernel::Picoseconds formula;
    kernel::Picoseconds paper_formula;
    std::size_t formula_joint = 0;  // the slowest i (1-based)
    Breakdown breakdown;
    std::vector<UnitUse> cpus;
    std::vector<UnitUse> links;
    std::vector<std::vector<double>> tau;  // per sample, as the host received it
    kernel::Recorder recording;
    // The channels and link channels the runner's transport made for the messages (not printed:
    // the invariant of a test that they grow with the messages and links, not the routes' hops).
    std::size_t transport_channels = 0;
};

}  // namespace tsim::runner
