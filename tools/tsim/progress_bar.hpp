#pragma once
// The progress of a command that simulates many runs (tsim sweep, tsim explore), drawn on stderr
// only when it is a terminal, so that piped and golden outputs never carry it.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace tsim::tools {

// "[=====>    ] 45/100 runs  12.3 runs/s  0:04 left" on a terminal's stderr, redrawn at most ten
// times a second.
class ProgressBar {
public:
    explicit ProgressBar(bool enabled) : enabled_(enabled), start_(Clock::now()), last_(start_) {}
    ~ProgressBar() { finish(); }
    // Ends the bar's line, so that what follows on the terminal starts on a line of its own.
    void finish() {
        if (drawn_) std::fputc('\n', stderr);
        drawn_ = false;
    }
    void update(std::size_t done, std::size_t total) {
        const auto now = Clock::now();
        if (!enabled_ || (done < total && now - last_ < std::chrono::milliseconds(100))) return;
        last_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
        const auto left = static_cast<long long>(rate > 0 ? static_cast<double>(total - done) / rate : 0);
        constexpr std::size_t width = 30;
        const std::size_t filled = total ? done * width / total : width;
        std::string bar(filled, '=');
        if (filled < width) bar += '>' + std::string(width - filled - 1, ' ');
        std::fprintf(stderr, "\r[%s] %zu/%zu runs  %.1f runs/s  %lld:%02lld left ", bar.c_str(), done, total, rate,
                     left / 60, left % 60);
        std::fflush(stderr);
        drawn_ = true;
    }

private:
    using Clock = std::chrono::steady_clock;
    bool enabled_;
    Clock::time_point start_, last_;
    bool drawn_ = false;
};

}  // namespace tsim::tools
