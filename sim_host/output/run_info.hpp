// A run's description for the metrics file: its whole configuration and the
// layout it drew, as JSON, and the program version.
#pragma once

#include "env/layout.hpp"
#include "output/format.hpp"
#include "sim/sim_config.hpp"

namespace swarmhh::sim::output {

// PROJECT_VERSION of the build (a compile definition).
const char *program_version();

Json scenario_json(const Scenario &s);
// Everything a run depends on (sim_config.hpp): scenario, robots,
// controller, seed, seconds, rates, noise, geometry, body, radio, cleaning,
// physics backend.
Json config_json(const SimConfig &c);
// Type, arena, surfaces, gaps, obstacle count, start area.
Json layout_json(const Layout &l);

}  // namespace swarmhh::sim::output
