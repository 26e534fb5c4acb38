// The Box2D backend of the physics seam (box2d_world.cpp): top-down, no
// gravity; the simulator's rule decides falls.
#pragma once

#include <memory>

#include "physics/physics_world.hpp"

namespace swarmhh::sim {

std::unique_ptr<PhysicsWorld> make_box2d_world(const PhysicsParams &params);

}  // namespace swarmhh::sim
