// Box2D's step timers where they cannot be interposed (a static Box2D,
// sim_host/CMakeLists.txt): Box2D keeps its own, and says so.
#include "physics/box2d_world.hpp"

namespace swarmhh::sim {

bool box2d_timers_silenced() { return false; }
bool box2d_set_profiling_timers(bool) { return false; }

}  // namespace swarmhh::sim
