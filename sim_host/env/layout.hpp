// A concrete environment drawn from a scenario: where the gaps, obstacles
// and start positions are. Robots know none of this (DESIGN.md: no map);
// only the simulator and its pictures do.
#pragma once

#include <vector>

#include "core/geom.hpp"
#include "core/rng.hpp"
#include "env/scenario.hpp"

namespace swarmhh::sim {

struct GapStrip {
    float lo = 0.0f;  // extent across the strips (x for vertical strips) [m]
    float hi = 0.0f;
};

struct Layout {
    EnvType type = EnvType::kEmpty;
    float width_m = 8.0f;
    float height_m = 8.0f;
    GapOrientation gap_orientation = GapOrientation::kVertical;
    std::vector<GapStrip> gaps;
    std::vector<Vec2> obstacles;
    float obstacle_radius_m = 0.67f;
    Vec2 start_centre;
    float start_radius_m = 1.2f;

    // True where there is no surface: inside a gap strip or off the arena.
    bool over_gap(Vec2 p) const;
    // Index of the surface under p (0 = the start side), -1 over a gap.
    int surface_index(Vec2 p) const;
    int surface_count() const { return static_cast<int>(gaps.size()) + 1; }
};

// The environment type a scenario describes (Environment II draws one per
// episode instead: see draw_episode_type).
EnvType scenario_env_type(const Scenario &s);
EnvType draw_episode_type(Rng &rng);

// Gaps and start area for `type`; no obstacles yet. Throws ScenarioError if
// the scenario cannot hold them.
Layout make_layout(const Scenario &s, EnvType type);

// `n` start poses inside the start area on the first surface, at least a
// robot diameter plus margin apart, random headings. The start area grows if
// it cannot hold them; layout.start_radius_m records the final size.
std::vector<Pose> place_robots(Layout &layout, int n, float robot_radius_m, Rng &rng);

// Obstacle centres spread roughly evenly at random (Poisson-disk rejection
// sampling): on a surface, not over a gap, clear of the walls, of the start
// area and of `keep_clear` points (robots), and at least a robot-wide
// passage apart. Throws ScenarioError naming the count that fitted when
// fewer than `count` can be placed.
std::vector<Vec2> place_obstacles(const Layout &layout, int count, float robot_radius_m,
                                  const std::vector<Vec2> &keep_clear, Rng &rng);

}  // namespace swarmhh::sim
