// The ODE 0.16 backend of the physics seam (ode_world.cpp): a 3-D world with
// gravity, where the facade's surfaces are static boxes with the gaps as
// real holes, and a robot whose support is gone falls.
#pragma once

#include <memory>

#include "physics/physics_world.hpp"

namespace swarmhh::sim {

std::unique_ptr<PhysicsWorld> make_ode_world(const PhysicsParams &params);

}  // namespace swarmhh::sim
