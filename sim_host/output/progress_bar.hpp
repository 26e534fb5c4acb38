// A progress bar on a terminal: percent done, simulated time and the
// real-time factor (simulated seconds per wall-clock second). It writes to
// its stream only (stderr by default) and only when that is a terminal, so
// it never changes any other output; wall-clock time enters here and
// nowhere else.
#pragma once

#include <chrono>
#include <cstdio>

#include "sim/simulation.hpp"

namespace swarmhh::sim::output {

class ProgressBar final : public RunObserver {
public:
    // Draws on `out` if `enabled`; see progress_bar_wanted().
    ProgressBar(std::FILE *out, bool enabled);

    void on_start(const Simulation &sim) override;
    void on_tick(const Simulation &sim) override;
    void on_finish(const Simulation &sim) override;

    bool enabled() const { return enabled_; }
    int redraws() const { return redraws_; }

private:
    void draw(const Simulation &sim, bool last);

    std::FILE *out_;
    bool enabled_;
    int redraws_ = 0;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

// True when stderr is a terminal and the user did not ask for quiet.
bool progress_bar_wanted(bool quiet);

}  // namespace swarmhh::sim::output
