#include "steady_window.hpp"

namespace tsim::runner {

using kernel::Picoseconds;

std::vector<t805::CpuAccount> Window::use(std::size_t node) const {
    std::vector<t805::CpuAccount> out = stop[node];
    const std::vector<t805::CpuAccount>& before = start[node];
    for (std::size_t a = 0; a < before.size(); ++a)
        for (std::size_t w = 0; w < t805::cpu_work_kinds; ++w) out[a].work[w] -= before[a].work[w];
    return out;
}

void SteadyWindow::sample_started(std::size_t t) {
    if (t + 1 == samples_) settled_.closed = true;  // nothing enters after this
}

void SteadyWindow::completed(std::size_t t, const SampleTimes& times, const std::function<AllAccounts()>& accounts) {
    const std::size_t n = t + 1;  // samples complete
    if (n == first_) {
        fixed_.begin = n;
        fixed_.start = accounts();
    }
    if (n == last_) {
        fixed_.end = n;
        fixed_.stop = accounts();
    }
    if (settled_.closed || n < first_) return;
    if (settled_.begin == 0) {
        if (const auto cycle = settling_cycle(times, t)) {
            settled_.begin = n;
            settled_.cycle = *cycle;
            settled_.start = n == first_ ? fixed_.start : accounts();
        }
        return;
    }
    if ((n - settled_.begin) % settled_.cycle == 0) {
        settled_.end = n;
        settled_.stop = accounts();
    }
    if (n == last_) settled_.closed = true;
}

const Window& SteadyWindow::chosen() const noexcept {
    const bool settled = settled_.begin > 0 && settled_.end >= settled_.begin + 2 * settled_.cycle;
    return settled ? settled_ : fixed_;
}

}  // namespace tsim::runner
