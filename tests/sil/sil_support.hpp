// Shared helpers for the software-in-the-loop tests: configurations with
// chosen start poses, and running a simulation to a time.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <string>
#include <vector>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <setjmp.h>
extern "C" {
#include <cmocka.h>  // its own extern "C" guard covers Windows only
}

#include "sim/simulation.hpp"

namespace sil {

using namespace swarmhh::sim;

// The physics backend the SIL tests run on: SWARMHH_SIL_PHYSICS (ctest
// sets it: label sil-box2d runs each test on "box2d", sil-ode on "ode"),
// box2d when unset.
inline std::string backend()
{
    const char *b = std::getenv("SWARMHH_SIL_PHYSICS");
    return b != nullptr && *b != '\0' ? std::string(b) : std::string("box2d");
}

inline bool on_ode() { return backend() == "ode"; }

// The firmware decides which gaps a line may cross from the Box2D fall
// rule (bridging.h, "Gaps a line can span": (n − 1) · d_dock). On ODE a
// rigid line tips as soon as its centre of mass passes the near edge, which
// for a pair on a 0.67 m gap, or a short line probing a wide one, comes
// before the far surface or the refusal (docs/physics.md, "Statics of a
// line over a gap"). A test whose claim rests on that rule is skipped on
// ODE, saying so, until the firmware's span follows the statics; call it
// first in the test (cmocka's skip() leaves by longjmp).
inline bool rests_on_the_span_rule()
{
    if (!on_ode()) return false;
    std::printf("skipped on ode: rests on the firmware's span rule, which assumes the Box2D fall rule "
                "(docs/physics.md, statics of a line over a gap)\n");
    return true;
}

// Exact sensors, so a test's expectations are not blurred by noise.
inline SimConfig quiet_config(const std::string &preset, int robots, double seconds, uint64_t seed = 1)
{
    SimConfig c;
    c.physics = backend();
    c.scenario = scenario_preset(preset);
    c.robots = robots;
    c.seconds = seconds;
    c.seed = seed;
    c.noise.enabled = false;
    return c;
}

// The gaps preset on the thesis's 8 m × 8 m surface (the preset itself is
// 20 m, docs/simulator.md): five 1.06 m surfaces with gaps at x = 1.064–1.734,
// 2.798–3.468, 4.532–5.202 and 6.266–6.936, where the tests that place robots
// by coordinates put them.
inline SimConfig narrow_gaps_config(int robots, double seconds, uint64_t seed = 1)
{
    SimConfig c = quiet_config("gaps", robots, seconds, seed);
    c.scenario.width_m = c.scenario.height_m = 8.0f;
    return c;
}

inline void run_until(Simulation &s, double t_s)
{
    while (s.time_s() < t_s - 1e-9) s.tick();
}

// Drive a robot with fixed wheel speeds [rad/s] from a script.
inline ScriptFn constant_wheels(float left, float right)
{
    return [left, right](const hal_t *hal, uint64_t) { hal_motor_set(hal, left, right); };
}

constexpr float kVmaxWheel = HAL_WHEEL_MAX_RADPS;  // V_max / R [rad/s]

}  // namespace sil
