// Scenarios: the environment a run happens in (chapter 3, §4.5, §5.5,
// §6.2.3), from a named preset or a TOML / JSON file. Validation collects
// every problem with the field it concerns, so a bad file is rejected with
// all its errors before anything runs.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmhh::sim {

enum class EnvType { kEmpty, kObstacles, kGaps, kGapsObstacles };
enum class GapOrientation { kVertical, kHorizontal };  // strips along y, or along x
enum class DirtPattern { kUniform, kPatchy };

struct Scenario {
    std::string name = "empty";
    float width_m = 8.0f;                 // §4.5.1: 8 m × 8 m (the empty_small preset;
    float height_m = 8.0f;                //   every other preset is 20 m × 20 m)
    int obstacles = 0;                    // §3.3: cylinders ...
    float obstacle_radius_m = 0.67f;      // ... of radius 0.67 m
    int gaps = 0;                         // §3.3: strips splitting the surface
    float gap_width_m = 0.67f;            // §3.3: 0.67 m, wider than a robot
    GapOrientation gap_orientation = GapOrientation::kVertical;
    // Dynamic obstacles: every `obstacle_period_s` seconds all obstacles move
    // to new random places (§5.5: 300, §6.2.3: 600); 0 = static.
    float obstacle_period_s = 0.0f;
    // Environment II (§6.2.3): a new environment type every episode.
    bool random_sequence = false;
    float episode_s = 0.0f;               // episode length for random_sequence
    DirtPattern dirt = DirtPattern::kUniform;
    float dirt_cell_m = 0.05f;            // resolution of the dirt field
    int patches = 12;                     // patchy dirt: number of dirty patches
    float patch_radius_m = 0.8f;
    // Start area: robots begin in a cluster around this point (on the first
    // surface when there are gaps); obstacles keep out of it.
    float start_x_m = -1.0f;              // < 0: centre of the first surface
    float start_y_m = -1.0f;              // < 0: arena centre
    float start_radius_m = 1.2f;
    // The physics backend this scenario asks for ("box2d" or "ode"); empty:
    // the run's (--physics, default box2d). A command-line --physics wins.
    std::string physics;
    // The swarm's radio key (docs/security.md): 32 hex digits, every robot
    // given it through hal.h's radio_key, so frames are authenticated
    // (format v2); empty, the default: unauthenticated v1 frames. A
    // command-line --radio-key wins.
    std::string radio_key;
};

// A radio key as 32 hex digits into key[0..15] (key may be null: only
// check); false, key untouched, for anything else.
bool parse_radio_key(const std::string &hex, uint8_t *key);

// A scenario problem: where (file, field) and what.
struct ScenarioError : std::runtime_error {
    explicit ScenarioError(const std::string &what) : std::runtime_error(what) {}
};

// The presets: empty, empty_small, obstacles, gaps, gaps_obstacles, dynamic_obstacles, random.
const std::vector<std::string> &scenario_preset_names();
// Throws ScenarioError for an unknown name.
Scenario scenario_preset(const std::string &name);

// Parse a .toml or .json scenario file. Keys are the Scenario fields; an
// optional "preset" key starts from that preset. Unknown keys, wrong types,
// out-of-range values and impossible layouts all throw ScenarioError whose
// message names the file and the field.
Scenario scenario_from_file(const std::string &path);

// Semantic checks shared by presets, files and the CLI (e.g. the gaps leave
// no surface wide enough for a robot). Returns the problems, empty if fine.
std::vector<std::string> scenario_problems(const Scenario &s);

std::string to_string(EnvType t);
std::string to_string(GapOrientation g);
std::string to_string(DirtPattern d);

}  // namespace swarmhh::sim
