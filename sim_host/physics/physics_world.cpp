// The physics seam's factory: a backend by name.
#include <stdexcept>

#include "physics/box2d_world.hpp"
#include "physics/ode_world.hpp"

namespace swarmhh::sim {

std::unique_ptr<PhysicsWorld> make_physics_world(const std::string &backend, const PhysicsParams &params)
{
    if (backend == "box2d") return make_box2d_world(params);
    if (backend == "ode") return make_ode_world(params);
    throw std::invalid_argument("unknown physics backend '" + backend + "' (have: box2d, ode)");
}

bool is_physics_backend(const std::string &backend) { return backend == "box2d" || backend == "ode"; }

}  // namespace swarmhh::sim
