// Fig. 4.13-style pictures of a run, drawn with cairo.
#include "output/map_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fontconfig/fontconfig.h>

#include "output/atomic_file.hpp"
#include "output/format.hpp"

namespace swarmhh::sim::output {
namespace {

constexpr Rgb kClean{0.96, 0.94, 0.88};     // clean surface: light sand
constexpr Rgb kDirty{0.40, 0.26, 0.13};     // untouched dirt: brown
constexpr Rgb kWall{0.25, 0.25, 0.28};
constexpr Rgb kTitleBg{0.12, 0.12, 0.14};
constexpr Rgb kTitleText{0.95, 0.95, 0.95};
constexpr Rgb kObstacle{0.55, 0.55, 0.55};
constexpr Rgb kObstacleEdge{0.35, 0.35, 0.35};
constexpr Rgb kRobotEdge{0.20, 0.20, 0.20};
constexpr Rgb kHeading{0.0, 0.0, 0.0};
constexpr Rgb kLink{0.95, 0.55, 0.10};      // a gripper joint
constexpr Rgb kFallen{0.85, 0.10, 0.10};
// One colour per robot for trajectories (Tableau 10), repeating.
constexpr Rgb kPathPalette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                                {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                                {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};
constexpr double kTwoPi = 6.283185307179586;
constexpr double kLinkWidth_m = 0.15;
constexpr double kHeadingWidth_m = 0.05;
constexpr double kMinRobotRadius_px = 1.5;  // robots stay visible on a huge arena
constexpr double kHaloExtra_px = 2.0;       // the halo is this much wider than the outline
constexpr double kTitleFontShare = 0.36;    // a title line's font size as a share of the strip
constexpr double kMinFont_px = 1.0;         // below a pixel, text is not drawn at all
constexpr int kFitRounds = 40;              // font fitting: tries before giving up on the text
constexpr double kTextMargin_px = 6.0;      // left and right margin of the title and the scale label
constexpr double kScaleBarShare = 0.25;     // the scale bar is at most this share of the arena's width

uint32_t argb(Rgb c)
{
    auto q = [](double v) { return static_cast<uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return 0xFF000000u | (q(c.r) << 16) | (q(c.g) << 8) | q(c.b);
}

void set_colour(cairo_t *cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

// The dirt under surface point p. Gap edges do not fall on the dirt grid: a
// cell whose centre is over a gap holds no dirt, yet part of it is surface.
// There the neighbouring surface cell speaks for it, so a gap's edge is not
// drawn as a clean stripe.
float surface_density(const Layout &layout, const DirtField &dirt, Vec2 p)
{
    const float cell = dirt.cell_m();
    auto centre = [cell](Vec2 q) {
        return Vec2{(std::floor(q.x / cell) + 0.5f) * cell, (std::floor(q.y / cell) + 0.5f) * cell};
    };
    if (!layout.over_gap(centre(p))) return dirt.density_at(p);
    const Vec2 c = centre(p);
    const Vec2 sx{p.x < c.x ? -cell : cell, 0.0f}, sy{0.0f, p.y < c.y ? -cell : cell};
    for (const Vec2 step : {sx, sy}) {
        const Vec2 q = p + step;
        if (!layout.over_gap(centre(q))) return dirt.density_at(q);
    }
    return dirt.density_at(p);
}

// Dirt and gaps pixel by pixel (each pixel shows the cell under its
// centre), the wall band around the arena, the title strip above and the
// scale bar's strip below.
void paint_field(cairo_surface_t *s, const MapFrame &f, int title_px, const Layout &layout, const DirtField &dirt)
{
    cairo_surface_flush(s);
    unsigned char *data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    const uint32_t wall = argb(kWall), title = argb(kTitleBg), gap = argb(kMapGapColour);
    // The ramp quantised once: 256 levels are all an 8-bit picture shows.
    uint32_t ramp[256];
    for (int k = 0; k < 256; ++k) ramp[k] = argb(map_dirt_colour(static_cast<float>(k) / 255.0f));
    for (int py = 0; py < f.height; ++py) {
        auto *row = reinterpret_cast<uint32_t *>(data + static_cast<ptrdiff_t>(py) * stride);
        if (py < title_px || py < f.arena_y0 || py >= f.arena_y0 + f.arena_h) {
            std::fill(row, row + f.width, py < title_px || py >= f.scale_y0 ? title : wall);
            continue;
        }
        const float y_m = static_cast<float>((f.arena_y0 + f.arena_h - py - 0.5) / f.px_per_m);
        for (int px = 0; px < f.width; ++px) {
            if (px < f.arena_x0 || px >= f.arena_x0 + f.arena_w) {
                row[px] = wall;
                continue;
            }
            const Vec2 p{static_cast<float>((px - f.arena_x0 + 0.5) / f.px_per_m), y_m};
            if (layout.over_gap(p)) {
                row[px] = gap;
            } else {
                const float d = std::clamp(surface_density(layout, dirt, p), 0.0f, 1.0f);
                row[px] = ramp[std::lround(d * 255.0f)];
            }
        }
    }
    cairo_surface_mark_dirty(s);
}

// The font size at which every line fits in `width_px` less the margins,
// at most `max_px`: text is shrunk, never cut.
double fitted_font_px(cairo_t *cr, const std::vector<std::string> &lines, double width_px, double max_px)
{
    const double room = width_px - 2.0 * kTextMargin_px;
    double size = max_px;
    // Hinting makes small text relatively wider than large text, so the
    // widest line is measured again at each smaller size (bounded: each
    // round shrinks by at least 3 %).
    for (int round = 0; round < kFitRounds && size >= kMinFont_px; ++round) {
        cairo_set_font_size(cr, size);
        double widest = 0.0;
        for (const std::string &line : lines) {
            cairo_text_extents_t e;
            cairo_text_extents(cr, line.c_str(), &e);
            widest = std::max({widest, e.x_advance, e.x_bearing + e.width});
        }
        if (widest <= room) return size;
        size *= std::min(0.97, room / widest);
    }
    return 0.0;  // nothing fits: draw no text rather than cut it
}

// A robot's outline: a light halo, then the dark edge over it.
void stroke_outline(cairo_t *cr, double edge_w)
{
    set_colour(cr, kMapHaloColour);
    cairo_set_line_width(cr, edge_w + kHaloExtra_px);
    cairo_stroke_preserve(cr);
    set_colour(cr, kRobotEdge);
    cairo_set_line_width(cr, edge_w);
    cairo_stroke(cr);
}

// The scale bar at the left of the strip below the arena: a light bar with
// end ticks, its length written beside it.
void draw_scale_bar(cairo_t *cr, const MapFrame &f, const MapStyle &style, double bar_m)
{
    const double len_px = bar_m * f.px_per_m;
    const double x0 = f.arena_x0, y = f.scale_y0 + 0.5 * style.scale_px, tick = 0.25 * style.scale_px;
    set_colour(cr, kTitleText);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x0 + len_px, y);
    cairo_move_to(cr, x0, y - tick);
    cairo_line_to(cr, x0, y + tick);
    cairo_move_to(cr, x0 + len_px, y - tick);
    cairo_line_to(cr, x0 + len_px, y + tick);
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, "%g m", bar_m);
    const double room = f.width - (x0 + len_px + kTextMargin_px);
    const double size = fitted_font_px(cr, {label}, room + 2.0 * kTextMargin_px, 0.6 * style.scale_px);
    if (size < kMinFont_px) return;
    cairo_set_font_size(cr, size);
    cairo_move_to(cr, x0 + len_px + kTextMargin_px, y + 0.35 * size);
    cairo_show_text(cr, label);
}

}  // namespace

MapStyle map_default_style() { return MapStyle{}; }

double map_scale_bar_m(float width_m)
{
    const double most = kScaleBarShare * static_cast<double>(width_m);
    if (!(most > 0.0)) return 0.0;
    double decade = std::pow(10.0, std::floor(std::log10(most)));
    for (;;) {
        for (const double k : {5.0, 2.0, 1.0})
            if (k * decade <= most * (1.0 + 1e-9)) return k * decade;
        decade /= 10.0;
    }
}

std::vector<std::string> map_title_lines(const Simulation &sim)
{
    const SimConfig &c = sim.config();
    int fallen = 0, failed = 0;
    for (int i = 0; i < sim.robot_count(); ++i) {
        fallen += sim.robot(i).fallen() ? 1 : 0;
        failed += sim.robot(i).failed() && !sim.robot(i).fallen() ? 1 : 0;
    }
    const bool mixed = std::any_of(c.robot_controllers.begin(), c.robot_controllers.end(),
                                   [&](const std::string &r) { return !r.empty() && r != c.controller; });
    char a[512], b[512];
    std::snprintf(a, sizeof a, "%s  |  %s%s  |  seed %llu", c.scenario.name.c_str(), c.controller.c_str(),
                  mixed ? " (some robots differ)" : "", static_cast<unsigned long long>(c.seed));
    const double team = sim.team_cleaned_m2();
    std::snprintf(b, sizeof b, "t = %.0f s  |  team cleaned %.1f m\xc2\xb2 (%.1f units)  |  %d robots, %d fallen, %d failed",
                  sim.time_s(), team, team / kUnitArea_m2, sim.robot_count(), fallen, failed);
    return {a, b};
}

MapFrame map_frame(float width_m, float height_m, const MapStyle &style)
{
    MapFrame f;
    const double longer = std::max(width_m, height_m);
    f.px_per_m = static_cast<double>(style.longer_side_px) / longer;
    f.arena_w = std::max(1, static_cast<int>(std::lround(width_m * f.px_per_m)));
    f.arena_h = std::max(1, static_cast<int>(std::lround(height_m * f.px_per_m)));
    f.arena_x0 = style.wall_px;
    f.arena_y0 = style.title_px + style.wall_px;
    f.width = f.arena_w + 2 * style.wall_px;
    f.scale_y0 = style.title_px + f.arena_h + 2 * style.wall_px;
    f.height = f.scale_y0 + style.scale_px;
    return f;
}

Rgb map_dirt_colour(float density)
{
    const double d = std::clamp(static_cast<double>(density), 0.0, 1.0);
    return {kClean.r + d * (kDirty.r - kClean.r), kClean.g + d * (kDirty.g - kClean.g), kClean.b + d * (kDirty.b - kClean.b)};
}

Rgb map_led_colour(hal_led_t led)
{
    switch (led) {
    case HAL_LED_RED: return {0.90, 0.15, 0.15};
    case HAL_LED_GREEN: return {0.15, 0.75, 0.25};
    case HAL_LED_BLUE: return {0.15, 0.35, 0.90};
    case HAL_LED_YELLOW: return {0.98, 0.85, 0.10};
    case HAL_LED_WHITE: return {1.0, 1.0, 1.0};
    default: return kRobotEdge;  // off: outline only, in this colour
    }
}

Surface render_map(const Simulation &sim, const MapStyle &style, const Trajectories &paths)
{
    const Layout &layout = sim.layout();
    const MapFrame f = map_frame(layout.width_m, layout.height_m, style);
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, f.width, f.height));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("cairo: cannot make the picture: ") +
                                 cairo_status_to_string(cairo_surface_status(surface.get())));
    paint_field(surface.get(), f, style.title_px, layout, sim.dirt());

    cairo_t *cr = cairo_create(surface.get());
    const double ppm = f.px_per_m;
    const double robot_r = std::max(kMinRobotRadius_px, static_cast<double>(sim.config().body.radius_m) * ppm);
    auto disc = [&](Vec2 c, double r_px) { cairo_arc(cr, f.x_px(c.x), f.y_px(c.y), r_px, 0.0, kTwoPi); };

    // Obstacles.
    for (const Vec2 &o : layout.obstacles) {
        disc(o, std::max(kMinRobotRadius_px, static_cast<double>(layout.obstacle_radius_m) * ppm));
        set_colour(cr, kObstacle);
        cairo_fill_preserve(cr);
        set_colour(cr, kObstacleEdge);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
    }

    // Trajectories, thin, under the robots.
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_width(cr, 1.2);
    for (size_t i = 0; i < paths.size(); ++i) {
        if (paths[i].size() < 2) continue;
        cairo_move_to(cr, f.x_px(paths[i][0].x), f.y_px(paths[i][0].y));
        for (size_t k = 1; k < paths[i].size(); ++k) cairo_line_to(cr, f.x_px(paths[i][k].x), f.y_px(paths[i][k].y));
        set_colour(cr, kPathPalette[i % (sizeof kPathPalette / sizeof kPathPalette[0])]);
        cairo_stroke(cr);
    }

    // Gripper links between connected robots.
    cairo_set_line_width(cr, std::max(2.0, kLinkWidth_m * ppm));
    set_colour(cr, kLink);
    for (int i = 0; i < sim.robot_count(); ++i) {
        const SimRobot &r = sim.robot(i);
        const int j = r.gripping();
        if (!r.alive() || j < 0 || !sim.robot(j).alive()) continue;
        const Vec2 a = r.pose().p, b = sim.robot(j).pose().p;
        cairo_move_to(cr, f.x_px(a.x), f.y_px(a.y));
        cairo_line_to(cr, f.x_px(b.x), f.y_px(b.y));
        cairo_stroke(cr);
    }

    // Robots: LED fill, outline on a halo, heading tick; fallen ones as a
    // red cross where they fell; failed ones grey and struck through, with
    // no heading tick: they run nothing.
    const double edge_w = std::max(1.0, robot_r * 0.12);
    for (int i = 0; i < sim.robot_count(); ++i) {
        const SimRobot &r = sim.robot(i);
        const Pose p = r.pose();
        const double cx = f.x_px(p.p.x), cy = f.y_px(p.p.y);
        if (!r.alive()) {
            const double a = robot_r * 0.8;
            cairo_set_line_width(cr, std::max(2.0, robot_r * 0.3));
            set_colour(cr, kFallen);
            cairo_move_to(cr, cx - a, cy - a);
            cairo_line_to(cr, cx + a, cy + a);
            cairo_move_to(cr, cx - a, cy + a);
            cairo_line_to(cr, cx + a, cy - a);
            cairo_stroke(cr);
            continue;
        }
        cairo_arc(cr, cx, cy, robot_r, 0.0, kTwoPi);
        if (r.failed()) {
            set_colour(cr, kMapFailedColour);
            cairo_fill_preserve(cr);
            stroke_outline(cr, edge_w);
            const double a = robot_r * 0.7071;  // the slash ends on the outline
            set_colour(cr, kRobotEdge);
            cairo_set_line_width(cr, std::max(1.0, robot_r * 0.2));
            cairo_move_to(cr, cx - a, cy + a);
            cairo_line_to(cr, cx + a, cy - a);
            cairo_stroke(cr);
            continue;
        }
        if (r.led() != HAL_LED_OFF) {
            set_colour(cr, map_led_colour(r.led()));
            cairo_fill_preserve(cr);
        }
        stroke_outline(cr, edge_w);
        // Heading: image y points down, so the tick goes to (cos h, -sin h).
        cairo_set_line_width(cr, std::max(1.0, kHeadingWidth_m * ppm));
        set_colour(cr, kHeading);
        cairo_move_to(cr, cx, cy);
        cairo_line_to(cr, cx + robot_r * std::cos(p.heading_rad), cy - robot_r * std::sin(p.heading_rad));
        cairo_stroke(cr);
    }

    // Title: two lines, the font shrunk until the longer one fits.
    const std::vector<std::string> title = map_title_lines(sim);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    const double size = fitted_font_px(cr, title, f.width, kTitleFontShare * style.title_px);
    if (size >= kMinFont_px) {
        cairo_set_font_size(cr, size);
        set_colour(cr, kTitleText);
        for (size_t k = 0; k < title.size(); ++k) {
            cairo_move_to(cr, kTextMargin_px, (0.42 + 0.44 * static_cast<double>(k)) * style.title_px);
            cairo_show_text(cr, title[k].c_str());
        }
    }
    if (style.scale_px > 0) draw_scale_bar(cr, f, style, map_scale_bar_m(layout.width_m));

    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(st));
    cairo_surface_flush(surface.get());
    return surface;
}

void write_png_atomic(cairo_surface_t *surface, const std::string &dir, const std::string &name)
{
    AtomicPath path(dir, name);
    const cairo_status_t st = cairo_surface_write_to_png(surface, path.temp_path().c_str());
    if (st != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error("cannot write " + path.temp_path() + ": " + cairo_status_to_string(st));
    path.commit();
}

void release_picture_caches()
{
    cairo_debug_reset_static_data();
    FcFini();
}

std::string snapshot_name(double t_s)
{
    const long long ms = std::llround(t_s * 1000.0);
    char buf[64];
    if (ms % 1000 == 0) std::snprintf(buf, sizeof buf, "snapshot_%07llds.png", ms / 1000);
    else std::snprintf(buf, sizeof buf, "snapshot_%07lld.%03llds.png", ms / 1000, ms % 1000);
    return buf;
}

MapPictures::MapPictures(std::string dir, MapStyle style, std::vector<double> snapshot_times_s)
    : dir_(std::move(dir)), style_(style), times_s_(std::move(snapshot_times_s))
{
    std::sort(times_s_.begin(), times_s_.end());
    times_s_.erase(std::unique(times_s_.begin(), times_s_.end()), times_s_.end());
}

void MapPictures::sample(const Simulation &sim)
{
    for (int i = 0; i < sim.robot_count(); ++i) {
        if (sim.robot(i).alive()) paths_[static_cast<size_t>(i)].push_back(sim.robot(i).pose().p);
    }
}

void MapPictures::snapshots_due(const Simulation &sim)
{
    while (next_ < times_s_.size() && sim.now_us() >= static_cast<uint64_t>(std::llround(times_s_[next_] * 1e6))) {
        write(sim, snapshot_name(times_s_[next_]));
        next_++;
    }
}

void MapPictures::write(const Simulation &sim, const std::string &name)
{
    Surface s = render_map(sim, style_, paths_);
    write_png_atomic(s.get(), dir_, name);
    written_.push_back(name);
}

void MapPictures::on_start(const Simulation &sim)
{
    if (style_.trajectories) {
        paths_.assign(static_cast<size_t>(sim.robot_count()), {});
        const double tick_s = 1.0 / sim.config().control_hz;
        sample_ticks_ = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(style_.trajectory_period_s / tick_s)));
        sample(sim);
    }
    episode_ = sim.episode();
    snapshots_due(sim);
}

void MapPictures::on_tick(const Simulation &sim)
{
    if (style_.trajectories) {
        if (sim.episode() != episode_) {  // a new environment: old paths no longer mean anything
            for (auto &p : paths_) p.clear();
            sample(sim);
        } else if (sim.ticks() % sample_ticks_ == 0) {
            sample(sim);
        }
    }
    episode_ = sim.episode();
    snapshots_due(sim);
}

void MapPictures::on_finish(const Simulation &sim) { write(sim, "final.png"); }

}  // namespace swarmhh::sim::output
