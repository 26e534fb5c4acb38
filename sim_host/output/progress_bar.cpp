// The terminal progress bar.
#include "output/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace swarmhh::sim::output {
namespace {

constexpr int kBarCells = 30;
constexpr std::chrono::milliseconds kRedrawPeriod{100};  // at most 10 redraws a second
constexpr uint64_t kCheckEveryTicks = 16;                // look at the clock this often

}  // namespace

bool progress_bar_wanted(bool quiet) { return !quiet && isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::FILE *out, bool enabled) : out_(out), enabled_(enabled && out != nullptr) {}

void ProgressBar::on_start(const Simulation &sim)
{
    start_ = last_draw_ = std::chrono::steady_clock::now();
    if (enabled_) draw(sim, false);
}

void ProgressBar::on_tick(const Simulation &sim)
{
    if (!enabled_ || sim.ticks() % kCheckEveryTicks != 0) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ < kRedrawPeriod) return;
    last_draw_ = now;
    draw(sim, false);
}

void ProgressBar::on_finish(const Simulation &sim)
{
    if (enabled_) draw(sim, true);
}

void ProgressBar::draw(const Simulation &sim, bool last)
{
    const double total = static_cast<double>(std::max<uint64_t>(1, sim.total_ticks()));
    const double frac = std::clamp(static_cast<double>(sim.ticks()) / total, 0.0, 1.0);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int cells = static_cast<int>(std::floor(frac * kBarCells));
    char bar[kBarCells + 1];
    for (int k = 0; k < kBarCells; ++k) bar[k] = k < cells ? '#' : '.';
    bar[kBarCells] = '\0';
    std::fprintf(out_, "\r[%s] %5.1f %%  t = %.0f / %.0f s", bar, 100.0 * frac, sim.time_s(), sim.config().seconds);
    if (wall_s > 0.0) std::fprintf(out_, "  %.1fx real time", sim.time_s() / wall_s);
    std::fprintf(out_, "\x1b[K%s", last ? "\n" : "");  // clear the rest of the line
    std::fflush(out_);
    redraws_++;
}

}  // namespace swarmhh::sim::output
