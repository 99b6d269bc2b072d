// Every shipped experiment (configs/experiments/*.json), every variant, host fed and free
// running, simulated with LinkModel::per_byte (the default) and with LinkModel::per_message: every
// field of the two reports must be equal, to the picosecond, the event and the bit of each double
// (sim/README.md, "Link model"). The runs are long enough for the steady window, and at two
// lengths, so that transfers meet in different states of the pipelines.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "topologies_test_support.hpp"
#include "tsim/formats/experiment.hpp"
#include "tsim/formats/json_reader.hpp"
#include "tsim/formats/robot_json.hpp"
#include "tsim/runner/experiment_runner.hpp"

namespace tsim::topologies::test {
namespace {

std::vector<std::string> shipped_experiments() {
    std::vector<std::string> files;
    for (const auto& f : std::filesystem::directory_iterator(source_path("configs/experiments")))
        if (f.path().extension() == ".json") files.push_back(f.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

void check_same_use(const std::vector<UnitUse>& a, const std::vector<UnitUse>& b) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].name == b[i].name);
        CHECK(a[i].utilisation == b[i].utilisation);
    }
}

void check_same(const VariantRun& a, const VariantRun& b) {
    CHECK(a.processors == b.processors);
    CHECK(a.window_begin == b.window_begin);
    CHECK(a.window_end == b.window_end);
    CHECK(a.period == b.period);
    CHECK(a.latency == b.latency);
    CHECK(a.first_sample == b.first_sample);
    CHECK(a.startup.first_tau == b.startup.first_tau);
    CHECK(a.startup.samples_to_settle == b.startup.samples_to_settle);
    CHECK(a.startup.cycle == b.startup.cycle);
    CHECK(a.startup.settled_at == b.startup.settled_at);
    CHECK(a.end_time == b.end_time);
    CHECK(a.events == b.events);
    CHECK(a.components.forward == b.components.forward);
    CHECK(a.components.backward == b.components.backward);
    CHECK(a.components.forward_to_forward == b.components.forward_to_forward);
    CHECK(a.components.forward_to_backward == b.components.forward_to_backward);
    CHECK(a.components.backward_to_backward == b.components.backward_to_backward);
    CHECK(a.components.next_forward_to_backward == b.components.next_forward_to_backward);
    CHECK(a.components.host_to_forward == b.components.host_to_forward);
    CHECK(a.components.backward_to_host == b.components.backward_to_host);
    CHECK(a.formula == b.formula);
    CHECK(a.paper_formula == b.paper_formula);
    CHECK(a.formula_joint == b.formula_joint);
    CHECK(a.breakdown.processor == b.breakdown.processor);
    CHECK(a.breakdown.cpu_sharing == b.breakdown.cpu_sharing);
    CHECK(a.breakdown.channel_instructions == b.breakdown.channel_instructions);
    CHECK(a.breakdown.forwarding == b.breakdown.forwarding);
    CHECK(a.breakdown.io == b.breakdown.io);
    CHECK(a.breakdown.scheduling == b.breakdown.scheduling);
    CHECK(a.breakdown.waiting == b.breakdown.waiting);
    check_same_use(a.cpus, b.cpus);
    check_same_use(a.links, b.links);
    CHECK(a.tau == b.tau);
}

}  // namespace

TEST_CASE("every shipped experiment reports the same with the per-message and the per-byte link model",
          "[runner][link_model]") {
    for (const std::string& file : shipped_experiments()) {
        const Experiment e = read_experiment(load_json_file(file), file);
        const dynamics::Robot robot = load_robot(e.robot_path);
        const HardwareSet per_byte = load_hardware(e);
        REQUIRE(per_byte.link.model == sim::LinkModel::per_byte);
        HardwareSet per_message = per_byte;
        per_message.link.model = sim::LinkModel::per_message;
        for (const std::size_t samples : {e.samples, std::size_t{120}})
            for (const auto& v : e.variants)
                for (const Feeding feeding : {Feeding::host_fed, Feeding::free_running}) {
                    INFO(file << ": " << to_string(v.variant) << ", " << to_string(feeding) << ", " << samples << " samples");
                    const VariantRun a = run_variant(e, v, robot, per_byte, samples, feeding);
                    const VariantRun b = run_variant(e, v, robot, per_message, samples, feeding);
                    REQUIRE(a.window_end > a.window_begin);
                    check_same(a, b);
                }
    }
}

}  // namespace tsim::topologies::test
