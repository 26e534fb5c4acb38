// The Box2D backend of the physics seam (box2d_world.cpp): top-down, no
// gravity; the simulator's rule decides falls.
#pragma once

#include <memory>

#include "physics/physics_world.hpp"

namespace swarmhh::sim {

std::unique_ptr<PhysicsWorld> make_box2d_world(const PhysicsParams &params);

// Box2D's step timers (box2d_timer.cpp): true when libbox2d's b2Timer calls
// land in the simulator's clock-free b2Timer, as they do in every program
// linked against the shared Box2D (the usual build).
bool box2d_timers_silenced();
// Forward b2Timer to Box2D's own clock-reading members again (on) or not
// (off, the default): the bench's before/after figure. Call between runs,
// never during one. False when Box2D's members cannot be found (a static
// Box2D, or no interposition), and then nothing changes.
bool box2d_set_profiling_timers(bool on);

}  // namespace swarmhh::sim
