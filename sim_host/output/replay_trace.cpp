// The replay trace: replay.json for swarmhh-view (see replay_trace.hpp).
#include "output/replay_trace.hpp"

#include <algorithm>
#include <cmath>

#include "output/atomic_file.hpp"

namespace swarmhh::sim::output {
namespace {

std::string base64(const std::vector<uint8_t> &b)
{
    static const char *k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string s;
    s.reserve((b.size() + 2) / 3 * 4);
    for (size_t i = 0; i < b.size(); i += 3) {
        const uint32_t n = (static_cast<uint32_t>(b[i]) << 16) | (i + 1 < b.size() ? b[i + 1] << 8 : 0u) |
                           (i + 2 < b.size() ? b[i + 2] : 0u);
        s += k[(n >> 18) & 63u];
        s += k[(n >> 12) & 63u];
        s += i + 1 < b.size() ? k[(n >> 6) & 63u] : '=';
        s += i + 2 < b.size() ? k[n & 63u] : '=';
    }
    return s;
}

uint64_t ticks_of(const Simulation &sim, double period_s)
{
    return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(period_s * sim.config().control_hz)));
}

}  // namespace

ReplayTrace::ReplayTrace(std::string dir, ReplayTraceConfig cfg) : dir_(std::move(dir)), cfg_(cfg) {}

Json ReplayTrace::dirt_frame(const Simulation &sim, int dirt_px)
{
    const DirtField &d = sim.dirt();
    const int block = std::max(1, static_cast<int>(std::ceil(static_cast<double>(std::max(d.nx(), d.ny())) / dirt_px)));
    const int w = (d.nx() + block - 1) / block, h = (d.ny() + block - 1) / block;
    std::vector<uint8_t> bytes(static_cast<size_t>(w) * static_cast<size_t>(h));
    for (int by = 0; by < h; ++by) {
        for (int bx = 0; bx < w; ++bx) {
            double sum = 0.0;
            int n = 0;
            for (int iy = by * block; iy < std::min(d.ny(), (by + 1) * block); ++iy)
                for (int ix = bx * block; ix < std::min(d.nx(), (bx + 1) * block); ++ix, ++n) sum += d.density(ix, iy);
            const double mean = n > 0 ? sum / n : 0.0;
            bytes[static_cast<size_t>(by) * static_cast<size_t>(w) + static_cast<size_t>(bx)] =
                static_cast<uint8_t>(std::lround(std::clamp(mean, 0.0, 1.0) * 255.0));
        }
    }
    return Json{{"t_s", json_double(sim.time_s())},
                {"w", w},
                {"h", h},
                {"cell_m", json_double(static_cast<double>(d.cell_m()) * block)},
                {"data", base64(bytes)}};
}

void ReplayTrace::sample(const Simulation &sim)
{
    const Layout &l = sim.layout();
    if (l.obstacles.size() != last_obstacles_.size() ||
        !std::equal(l.obstacles.begin(), l.obstacles.end(), last_obstacles_.begin(),
                    [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; })) {
        Json c = Json::array();
        for (const Vec2 &p : l.obstacles) c.push_back(Json::array({json_float(p.x), json_float(p.y)}));
        obstacles_.push_back(Json{{"t_s", json_double(sim.time_s())}, {"centres", c}});
        last_obstacles_ = l.obstacles;
    }
    Json links = Json::array(), state = Json::array();
    for (int i = 0; i < sim.robot_count(); ++i) {
        const SimRobot &r = sim.robot(i);
        if (r.gripping() >= 0) links.push_back(Json::array({r.id(), sim.robot(r.gripping()).id()}));
        state.push_back(r.fallen() ? "fallen" : r.failed() ? "failed" : r.removed() ? "removed" : "running");
    }
    samples_.push_back(Json{{"t_s", json_double(sim.time_s())}, {"links", links}, {"state", state}});
}

void ReplayTrace::on_start(const Simulation &sim)
{
    dirt_every_ = ticks_of(sim, cfg_.dirt_period_s);
    sample_every_ = ticks_of(sim, cfg_.sample_period_s);
    sample(sim);
    dirt_.push_back(dirt_frame(sim, cfg_.dirt_px));
}

void ReplayTrace::on_tick(const Simulation &sim)
{
    if (sim.ticks() % sample_every_ == 0) sample(sim);
    if (sim.ticks() % dirt_every_ == 0) dirt_.push_back(dirt_frame(sim, cfg_.dirt_px));
}

void ReplayTrace::on_finish(const Simulation &sim)
{
    if (sim.ticks() % dirt_every_ != 0) dirt_.push_back(dirt_frame(sim, cfg_.dirt_px));
    const Layout &l = sim.layout();
    Json gaps = Json::array();
    for (const GapStrip &g : l.gaps) gaps.push_back(Json::array({json_float(g.lo), json_float(g.hi)}));
    Json j{{"format", "swarmhh-replay-trace 1"},
           {"arena", Json{{"width_m", json_float(l.width_m)}, {"height_m", json_float(l.height_m)}}},
           {"gaps", gaps},
           {"obstacle_radius_m", json_float(l.obstacle_radius_m)},
           {"gap_orientation", to_string(l.gap_orientation)},
           {"robot_radius_m", json_float(sim.config().geometry.radius_m)},
           {"sample_period_s", json_double(cfg_.sample_period_s)},
           {"dirt_period_s", json_double(cfg_.dirt_period_s)},
           {"obstacles", obstacles_},
           {"samples", samples_},
           {"dirt", dirt_}};
    write_file_atomic(dir_, "replay.json", j.dump());
}

}  // namespace swarmhh::sim::output
