// Pictures of a run in the form of the thesis's Fig. 4.13: the dirt density
// as a colour ramp (dirty = brown, clean = light), gaps black, walls,
// obstacles as grey discs, robots as discs filled with their LED colour and
// a heading tick (outlined dark on a light halo, so they show on dirt too),
// gripper links as thick lines, fallen robots as red crosses where they
// fell, failed robots (--fail) as grey discs struck through, optional
// trajectories; a two-line title (scenario, controller, seed; time, cleaned
// area, robots) fitted to the width, and a scale bar below the arena.
// Drawn with cairo into an ARGB32 image and written as PNG.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <cairo.h>

#include "core/geom.hpp"
#include "env/layout.hpp"
#include "sim/simulation.hpp"

namespace swarmhh::sim::output {

struct MapStyle {
    int longer_side_px = 800;          // the arena's longer side in the picture [px]
    int wall_px = 6;                   // wall band around the arena [px]
    int title_px = 36;                 // title strip above it, two lines [px]
    int scale_px = 20;                 // strip below it holding the scale bar [px]
    bool trajectories = false;         // draw each robot's sampled path since the start
    double trajectory_period_s = 1.0;  // sampling period of those paths [s]
};
MapStyle map_default_style();

// Where the arena sits in the picture: world (x right, y up) to pixels
// (x right, y down).
struct MapFrame {
    double px_per_m = 100.0;
    int arena_x0 = 0, arena_y0 = 0;  // the arena's top-left corner [px]
    int arena_w = 0, arena_h = 0;    // [px]
    int scale_y0 = 0;                // the scale bar strip's top [px]
    int width = 0, height = 0;       // the whole picture [px]
    double x_px(float x_m) const { return arena_x0 + static_cast<double>(x_m) * px_per_m; }
    double y_px(float y_m) const { return arena_y0 + static_cast<double>(arena_h) - static_cast<double>(y_m) * px_per_m; }
};
MapFrame map_frame(float width_m, float height_m, const MapStyle &style);

// The colours, as 0..1 RGB, so tests can check them.
struct Rgb {
    double r, g, b;
};
Rgb map_dirt_colour(float density);  // 0 clean → light, 1 untouched → brown
constexpr Rgb kMapGapColour{0.0, 0.0, 0.0};
Rgb map_led_colour(hal_led_t led);   // the fill; HAL_LED_OFF has none (outline only)
constexpr Rgb kMapFailedColour{0.55, 0.55, 0.58};  // a failed robot's fill, whatever its LED
constexpr Rgb kMapHaloColour{0.98, 0.98, 0.98};    // the light ring under every robot outline

// The scale bar's length for an arena `width_m` wide: the largest 1, 2 or 5
// x 10^k m that is at most a quarter of the width [m].
double map_scale_bar_m(float width_m);

// The title's two lines: "scenario  |  controller  |  seed N" and
// "t = T s  |  team cleaned A m² (U units)  |  R robots, F fallen, X failed".
std::vector<std::string> map_title_lines(const Simulation &sim);

struct SurfaceDeleter {
    void operator()(cairo_surface_t *s) const { cairo_surface_destroy(s); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

// Paths per robot index (empty: none drawn).
using Trajectories = std::vector<std::vector<Vec2>>;

// The run as it is now.
Surface render_map(const Simulation &sim, const MapStyle &style, const Trajectories &paths);
// Write `surface` as dir/name (PNG) atomically; throws std::runtime_error.
void write_png_atomic(cairo_surface_t *surface, const std::string &dir, const std::string &name);

// Free cairo's and fontconfig's process-wide caches (the title text loads
// fonts). Call once at exit, after every picture is written, so leak
// checkers (LeakSanitizer in the host build) see a clean exit; no picture
// may be drawn afterwards.
void release_picture_caches();

// "snapshot_0000600s.png" for 600 s; fractions of a second as
// "snapshot_0000012.500s.png".
std::string snapshot_name(double t_s);

// Writes snapshot_<t>s.png when the simulated time reaches each of
// `snapshot_times_s`, and final.png at the finish.
class MapPictures final : public RunObserver {
public:
    MapPictures(std::string dir, MapStyle style, std::vector<double> snapshot_times_s);

    void on_start(const Simulation &sim) override;
    void on_tick(const Simulation &sim) override;
    void on_finish(const Simulation &sim) override;

    const std::vector<std::string> &written() const { return written_; }
    const Trajectories &trajectories() const { return paths_; }

private:
    void sample(const Simulation &sim);
    void snapshots_due(const Simulation &sim);
    void write(const Simulation &sim, const std::string &name);

    std::string dir_;
    MapStyle style_;
    std::vector<double> times_s_;
    size_t next_ = 0;
    Trajectories paths_;
    uint64_t sample_ticks_ = 1;
    int episode_ = 0;
    std::vector<std::string> written_;
};

}  // namespace swarmhh::sim::output
