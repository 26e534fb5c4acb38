// Sensor models of the simulated robot (§3.2.2, DESIGN.md's robot table):
// the IR ring (HAL_IR_COUNT rays), front and back gap sensors, four dirt-camera cones and
// the gripper camera, computed from the world's geometry (so they do not
// depend on the physics backend), with configurable noise.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geom.hpp"
#include "core/rng.hpp"
#include "env/dirt_field.hpp"
#include "env/layout.hpp"
#include "swarmhh/hal/hal.h"  // robot_facts.h and the sensor enums

namespace swarmhh::sim {

struct SensorNoise {
    // Plausible defaults for a small robot; set `enabled = false` (CLI:
    // --no-noise) for exact readings.
    bool enabled = true;
    float ir_sigma = 0.01f;          // proximity units (0..1)
    float dirt_sigma = 0.02f;        // dirty fraction
    float gps_sigma_m = 0.01f;       // 1 cm
    float compass_sigma_rad = 0.005f;  // 0.3°
    float gap_flip_prob = 0.0f;      // chance a gap reading is wrong
};

// The sensor models' geometry; the defaults are the robot's facts
// (swarmhh/hal/robot_facts.h, where each says its source). A run may vary
// them (sensitivity runs); the firmware always assumes the facts.
struct RobotGeometry {
    float radius_m = HAL_BODY_RADIUS_M;
    float ir_range_m = HAL_IR_RANGE_M;
    float gap_sensor_offset_m = HAL_GAP_SENSOR_OFFSET_M;  // g_f, g_b ahead of / behind the centre
    float dirt_radius_m = HAL_DIRT_RANGE_M;
    // The gripper arm holds a neighbour whose body is within this of ours,
    // in front (and no nearer than HAL_GRIPPER_MIN_GAP_M) ...
    float gripper_reach_m = HAL_GRIPPER_REACH_M;
    float gripper_align_rad = HAL_GRIPPER_ALIGN_RAD;  // ... and within this bearing of straight ahead
};

// Discs the IR ring can see: robots (owner = robot index) and obstacles
// (owner = -1), bucketed in a uniform grid for neighbour queries.
struct Disc {
    Vec2 c;
    float r;
    int owner;
};

// The fixed discs (pillars) are bucketed once per layout, the moving ones
// (robots) every tick; each bucket stores its discs themselves, so a query
// reads them in a row. A query visits the cells row by row and, in each,
// the fixed discs in the order given, then the moving ones in the order
// given: the order one list of both (fixed first) would give.
class DiscIndex {
public:
    // The grid over the arena, and the fixed discs in it.
    void set_fixed(const std::vector<Disc> &fixed, float width_m, float height_m, float cell_m);
    // The moving discs (after set_fixed).
    void set_moving(const std::vector<Disc> &moving);
    template <typename F>
    void for_each_near(Vec2 p, float reach_m, F &&f) const
    {
        if (fixed_.start.empty() || moving_.start.empty()) return;
        const int x0 = clampi(static_cast<int>((p.x - reach_m) / cell_)), x1 = clampi(static_cast<int>((p.x + reach_m) / cell_));
        const int y0 = clampy(static_cast<int>((p.y - reach_m) / cell_)), y1 = clampy(static_cast<int>((p.y + reach_m) / cell_));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const size_t c = static_cast<size_t>(y) * static_cast<size_t>(nx_) + static_cast<size_t>(x);
                for (uint32_t i = fixed_.start[c]; i < fixed_.start[c + 1]; ++i) f(fixed_.discs[i]);
                for (uint32_t i = moving_.start[c]; i < moving_.start[c + 1]; ++i) f(moving_.discs[i]);
            }
        }
    }

private:
    struct Buckets {
        std::vector<uint32_t> start;  // per cell, its first disc; one past the end last
        std::vector<Disc> discs;      // by cell, in the order given within a cell
    };
    void bucket(const std::vector<Disc> &in, Buckets &out);
    int clampi(int v) const { return v < 0 ? 0 : (v >= nx_ ? nx_ - 1 : v); }
    int clampy(int v) const { return v < 0 ? 0 : (v >= ny_ ? ny_ - 1 : v); }
    Buckets fixed_, moving_;
    std::vector<uint32_t> cell_of_, fill_;  // bucket()'s scratch, kept to spare allocations
    int nx_ = 1, ny_ = 1;
    float cell_ = 2.0f;
};

// IR proximities of robot `self` at `pose` (hal.h's linear model), noise-free.
void ir_ring(const DiscIndex &index, const Layout &layout, int self, Pose pose,
             const RobotGeometry &g, float out[HAL_IR_COUNT]);
// Gap sensor points.
Vec2 gap_sensor_point(Pose pose, bool front, const RobotGeometry &g);
// The four dirt cones (90° wide, HAL_DIRT_CONE_HALF_ANGLE_RAD either side),
// noise-free, in hal_dirt_camera_t order: front, left, back, right.
void dirt_cameras(const DirtField &field, const ConePattern &cone, Pose pose, float out[HAL_DIRT_COUNT]);

// Adds noise in place and clamps to [0, 1].
void add_unit_noise(float *v, int n, float sigma, Rng &rng);

}  // namespace swarmhh::sim
