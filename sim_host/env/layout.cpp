// Drawing gaps, start poses and obstacles for a scenario.
#include "env/layout.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace swarmhh::sim {
namespace {

constexpr float kPi = 3.14159265358979f;

// Points bucketed by a grid of `cell` (≥ the query distance), so placing
// thousands of obstacles or robots stays linear rather than quadratic.
class PointGrid {
public:
    PointGrid(float width, float height, float cell)
        : cell_(cell), nx_(std::max(1, static_cast<int>(width / cell) + 1)), ny_(std::max(1, static_cast<int>(height / cell) + 1)),
          cells_(static_cast<size_t>(nx_) * static_cast<size_t>(ny_))
    {
    }
    void add(Vec2 p) { cells_[index(cx(p.x), cy(p.y))].push_back(p); }
    // Whether a stored point lies closer than d (d <= cell) to p.
    bool any_within(Vec2 p, float d) const
    {
        const int x = cx(p.x), y = cy(p.y);
        for (int j = std::max(0, y - 1); j <= std::min(ny_ - 1, y + 1); ++j)
            for (int i = std::max(0, x - 1); i <= std::min(nx_ - 1, x + 1); ++i)
                for (const Vec2 &q : cells_[index(i, j)])
                    if (length_sq(q - p) < d * d) return true;
        return false;
    }

private:
    int cx(float x) const { return std::clamp(static_cast<int>(x / cell_), 0, nx_ - 1); }
    int cy(float y) const { return std::clamp(static_cast<int>(y / cell_), 0, ny_ - 1); }
    size_t index(int i, int j) const { return static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i); }
    float cell_;
    int nx_, ny_;
    std::vector<std::vector<Vec2>> cells_;
};

// Across-strip coordinate of p.
float across(const Layout &l, Vec2 p) { return l.gap_orientation == GapOrientation::kVertical ? p.x : p.y; }
float across_extent(const Layout &l) { return l.gap_orientation == GapOrientation::kVertical ? l.width_m : l.height_m; }

// Extent [lo, hi] of surface k across the strips.
void surface_extent(const Layout &l, int k, float &lo, float &hi)
{
    lo = k == 0 ? 0.0f : l.gaps[static_cast<size_t>(k - 1)].hi;
    hi = k == static_cast<int>(l.gaps.size()) ? across_extent(l) : l.gaps[static_cast<size_t>(k)].lo;
}

}  // namespace

bool Layout::over_gap(Vec2 p) const
{
    if (p.x < 0.0f || p.y < 0.0f || p.x > width_m || p.y > height_m) return true;
    const float a = across(*this, p);
    for (const GapStrip &g : gaps) {
        if (a >= g.lo && a <= g.hi) return true;
    }
    return false;
}

int Layout::surface_index(Vec2 p) const
{
    if (over_gap(p)) return -1;
    const float a = across(*this, p);
    int k = 0;
    for (const GapStrip &g : gaps) {
        if (a > g.hi) ++k;
    }
    return k;
}

EnvType scenario_env_type(const Scenario &s)
{
    if (s.gaps > 0) return s.obstacles > 0 ? EnvType::kGapsObstacles : EnvType::kGaps;
    return s.obstacles > 0 ? EnvType::kObstacles : EnvType::kEmpty;
}

EnvType draw_episode_type(Rng &rng)
{
    // §6.2.3: Environment II draws from empty, obstacles and gaps.
    const EnvType kinds[3] = {EnvType::kEmpty, EnvType::kObstacles, EnvType::kGaps};
    return kinds[static_cast<int>(rng.unit() * 3.0) % 3];
}

Layout make_layout(const Scenario &s, EnvType type)
{
    Layout l;
    l.type = type;
    l.width_m = s.width_m;
    l.height_m = s.height_m;
    l.gap_orientation = s.gap_orientation;
    l.obstacle_radius_m = s.obstacle_radius_m;
    l.start_radius_m = s.start_radius_m;
    const bool with_gaps = type == EnvType::kGaps || type == EnvType::kGapsObstacles;
    const int n_gaps = with_gaps ? (s.gaps > 0 ? s.gaps : 4) : 0;
    const float extent = across_extent(l);
    const float surface = (extent - static_cast<float>(n_gaps) * s.gap_width_m) / static_cast<float>(n_gaps + 1);
    if (surface < 0.8f) {
        std::ostringstream m;
        m << "gaps: " << n_gaps << " gaps leave surfaces of " << surface << " m, narrower than a robot needs";
        throw ScenarioError(m.str());
    }
    for (int i = 0; i < n_gaps; ++i) {
        const float lo = static_cast<float>(i + 1) * surface + static_cast<float>(i) * s.gap_width_m;
        l.gaps.push_back({lo, lo + s.gap_width_m});
    }
    // Default start: the middle of the first surface.
    float lo, hi;
    surface_extent(l, 0, lo, hi);
    const float a = s.start_x_m >= 0.0f ? s.start_x_m : 0.5f * (lo + hi);
    const float b = s.start_y_m >= 0.0f ? s.start_y_m
                                        : 0.5f * (l.gap_orientation == GapOrientation::kVertical ? l.height_m : l.width_m);
    l.start_centre = l.gap_orientation == GapOrientation::kVertical ? Vec2{a, b} : Vec2{b, a};
    return l;
}

std::vector<Pose> place_robots(Layout &l, int n, float robot_radius_m, Rng &rng)
{
    const float margin = robot_radius_m + 0.05f;   // off walls and gap edges
    const float spacing = 2.0f * robot_radius_m + 0.1f;
    const int start_surface = l.surface_index(l.start_centre);
    // Start no smaller than what n robots need at 40 % packing.
    l.start_radius_m = std::max(l.start_radius_m, std::sqrt(static_cast<float>(n) * spacing * spacing / (0.4f * kPi)));
    std::vector<Pose> poses;
    for (int attempt_round = 0; static_cast<int>(poses.size()) < n; ++attempt_round) {
        if (attempt_round > 0) l.start_radius_m *= 1.25f;  // did not fit: widen the start area
        if (attempt_round > 40) throw ScenarioError("robots: cannot place the robots on the start surface");
        poses.clear();
        PointGrid grid(l.width_m, l.height_m, spacing);
        for (int tries = 0; tries < 200 * n && static_cast<int>(poses.size()) < n; ++tries) {
            const float r = l.start_radius_m * static_cast<float>(std::sqrt(rng.unit()));
            const float th = static_cast<float>(rng.uniform(-kPi, kPi));
            const Vec2 p = l.start_centre + r * unit_from_angle(th);
            bool ok = p.x >= margin && p.y >= margin && p.x <= l.width_m - margin && p.y <= l.height_m - margin;
            // Whole body on the start surface.
            for (int k = 0; ok && k < 8; ++k) {
                const Vec2 edge = p + margin * unit_from_angle(static_cast<float>(k) * kPi / 4.0f);
                ok = l.surface_index(edge) == start_surface;
            }
            ok = ok && !grid.any_within(p, spacing);
            if (ok) {
                poses.push_back({p, static_cast<float>(rng.uniform(-kPi, kPi))});
                grid.add(p);
            }
        }
    }
    return poses;
}

std::vector<Vec2> place_obstacles(const Layout &l, int count, float robot_radius_m,
                                  const std::vector<Vec2> &keep_clear, Rng &rng)
{
    const float r = l.obstacle_radius_m;
    const float passage = 2.0f * robot_radius_m + 0.1f;  // a robot fits between two obstacles
    const float min_sep = 2.0f * r + passage;
    std::vector<Vec2> out;
    PointGrid placed(l.width_m, l.height_m, min_sep);
    const float clear_of_robots = r + robot_radius_m + 0.2f;
    PointGrid robots(l.width_m, l.height_m, std::max(clear_of_robots, 0.1f));
    for (const Vec2 &q : keep_clear) robots.add(q);
    const int max_tries = 300 * count + 1000;
    for (int tries = 0; tries < max_tries && static_cast<int>(out.size()) < count; ++tries) {
        // Off the walls by a robot-wide passage too: a pillar nearer a wall
        // than a robot's width leaves a slot a robot can wedge into for good.
        const float m = r + passage;
        const Vec2 p{static_cast<float>(rng.uniform(m, l.width_m - m)),
                     static_cast<float>(rng.uniform(m, l.height_m - m))};
        bool ok = length(p - l.start_centre) >= l.start_radius_m + r + robot_radius_m;
        // The whole pillar stands on one surface.
        for (int k = 0; ok && k < 8; ++k) {
            ok = !l.over_gap(p + r * unit_from_angle(static_cast<float>(k) * kPi / 4.0f));
        }
        ok = ok && !robots.any_within(p, clear_of_robots) && !placed.any_within(p, min_sep);
        if (ok) {
            out.push_back(p);
            placed.add(p);
        }
    }
    if (static_cast<int>(out.size()) < count) {
        std::ostringstream m;
        // What no longer fits is the obstacles beside the start area the
        // team needs (place_robots grows it with the team), so say so.
        m << "obstacles: only " << out.size() << " of " << count << " obstacles of radius " << r
          << " m fit on a " << l.width_m << " m x " << l.height_m << " m arena with a robot-wide passage between them";
        if (!keep_clear.empty())
            m << " once the start area of " << keep_clear.size() << " robots (radius " << std::round(l.start_radius_m * 10.0f) / 10.0f
              << " m) is kept clear";
        m << "; make the arena larger (--width and --height, or width_m and height_m in a scenario file), use fewer "
             "robots, or lower the count (obstacles in a scenario file)";
        throw ScenarioError(m.str());
    }
    return out;
}

}  // namespace swarmhh::sim
