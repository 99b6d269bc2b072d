// The runner's transport makes a number of channels that grows with the messages and the links,
// not with the hops of the routes: on a pipeline fed from one end, joint i's host messages cross
// about i transputers, so the hops grow quadratically in the joints, and a channel per message and
// hop (as the transport once made: 33 MiB for 256 joints, tools/README.md "Large arms") made the
// memory quadratic too.
#include <catch2/catch.hpp>

#include <cstddef>
#include <vector>

#include "runner_test_support.hpp"
#include "tsim/network/link_graph.hpp"
#include "tsim/network/placement.hpp"

using namespace tsim::topologies;
using namespace tsim::topologies::test;

TEST_CASE("the transport's channels grow linearly in the joints while the routes' hops grow quadratically",
          "[runner][memory]") {
    // The modified version (one transputer per joint, in pipeline order from the host's) of arms
    // of 8 to 24 joints on three cabled Fast9 boards, 4 joints apart: every 4 joints add the same
    // messages and pipeline links, so the channel count's steps must all be equal (an exact
    // invariant: no tolerance), while the steps of the routes' total hops must grow.
    std::vector<std::size_t> channels, hops;
    for (std::size_t n = 8; n <= 24; n += 4) {
        INFO("joints " << n);
        nlohmann::json changes = general_arm(n, "transport_memory");
        changes["variants"] = {"modified"};
        const Runs r = run_all(changes, 4);
        REQUIRE(r.runs.size() == 1);
        channels.push_back(r.runs[0].transport_channels);
        const VariantSpec& v = r.experiment.variants[0];
        const Placement placement = place_tasks(v.mapping, n, v.platform, link_graph(v.platform));
        std::size_t total = 0;
        for (const auto& m : placement.messages) total += m.route.hops.size();
        hops.push_back(total);
    }
    for (std::size_t k = 1; k + 1 < channels.size(); ++k) {
        INFO("from " << 8 + 4 * (k - 1) << " joints: channels " << channels[k - 1] << ", " << channels[k] << ", " << channels[k + 1]
                     << "; hops " << hops[k - 1] << ", " << hops[k] << ", " << hops[k + 1]);
        CHECK(channels[k + 1] - channels[k] == channels[k] - channels[k - 1]);
        CHECK(hops[k + 1] - hops[k] > hops[k] - hops[k - 1]);
    }
}
