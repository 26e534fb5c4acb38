// Scenario presets and semantic validation.
#include "env/scenario.hpp"

#include <algorithm>
#include <sstream>

namespace swarmhh::sim {

const std::vector<std::string> &scenario_preset_names()
{
    static const std::vector<std::string> names = {
        "empty", "empty_small", "obstacles", "gaps", "gaps_obstacles", "dynamic_obstacles", "random"};
    return names;
}

// 50 pillars of radius 0.67 m (§3.3) cover 70.5 m², more than the whole
// 8 m × 8 m surface of §4.5.1, and on 8 m with 4 gaps each surface is
// 1.06 m wide, narrower than one pillar. The thesis's counts and sizes cannot
// all hold at once; the presets keep the counts and the pillar size and use
// a 20 m × 20 m surface wherever obstacles are present (18 % covered, a
// robot-wide passage between pillars). §3.3 allows this: the area is set per
// experiment and always large enough that robots never run out of surface.
// The gaps preset is 20 m × 20 m too: on 1.06 m surfaces no line of robots
// along x (members 0.745 m apart) can form, so nothing could ever bridge a
// gap and environment (c) would only test staying on one strip; 20 m leaves
// five 3.46 m surfaces, as in gaps_obstacles.
// The empty preset is 20 m × 20 m as well, so the four environment types
// differ only in what stands on the surface: on 8 m × 8 m five robots have
// removed 80 % of its 21.5 units of dirt by interval 10–19 of chapter 4's
// 50 (docs/simulator.md), so comparisons there measure saturation,
// and against 20 m environments they flip (a heuristic that covers ground
// cleans less on 8 m only because there is less to clean). The 8 m surface
// of §4.5.1 stays available as empty_small.
constexpr float kArena_m = 20.0f;
constexpr float kSmallArena_m = 8.0f;  // §4.5.1: 8 m × 8 m

Scenario scenario_preset(const std::string &name)
{
    Scenario s;
    s.name = name;
    if (name == "empty") {                 // Fig. 4.13(a), on the common 20 m surface
        s.width_m = s.height_m = kArena_m;
    } else if (name == "empty_small") {    // §4.5.1's 8 m × 8 m surface (saturates: see above)
        s.width_m = s.height_m = kSmallArena_m;
    } else if (name == "obstacles") {      // Fig. 4.13(b): 50 obstacles
        s.obstacles = 50;
        s.width_m = s.height_m = kArena_m;
    } else if (name == "gaps") {           // Fig. 4.13(c): 4 gaps, 5 surfaces
        s.gaps = 4;
        s.width_m = s.height_m = kArena_m;
    } else if (name == "gaps_obstacles") { // Fig. 4.13(d): 4 gaps and 30 obstacles
        s.gaps = 4;
        s.obstacles = 30;
        s.width_m = s.height_m = kArena_m;
    } else if (name == "dynamic_obstacles") {  // §5.5: obstacles move every 300 s
        s.obstacles = 50;
        s.obstacle_period_s = 300.0f;
        s.width_m = s.height_m = kArena_m;
    } else if (name == "random") {         // §6.2.3 Environment II
        s.random_sequence = true;
        s.episode_s = 600.0f;
        s.width_m = s.height_m = kArena_m;  // some episodes have obstacles
    } else {
        std::string known;
        for (const auto &n : scenario_preset_names()) known += (known.empty() ? "" : ", ") + n;
        throw ScenarioError("unknown scenario preset '" + name + "' (known: " + known + ")");
    }
    return s;
}

bool parse_radio_key(const std::string &hex, uint8_t *key)
{
    constexpr size_t kKeyBytes = 16;
    if (hex.size() != 2 * kKeyBytes) return false;
    uint8_t out[kKeyBytes];
    for (size_t i = 0; i < kKeyBytes; ++i) {
        unsigned byte = 0;
        for (size_t d = 0; d < 2; ++d) {
            const char c = hex[2 * i + d];
            unsigned v;
            if (c >= '0' && c <= '9') v = static_cast<unsigned>(c - '0');
            else if (c >= 'a' && c <= 'f') v = static_cast<unsigned>(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F') v = static_cast<unsigned>(c - 'A' + 10);
            else return false;
            byte = byte << 4 | v;
        }
        out[i] = static_cast<uint8_t>(byte);
    }
    if (key != nullptr) std::copy(out, out + kKeyBytes, key);
    return true;
}

std::vector<std::string> scenario_problems(const Scenario &s)
{
    std::vector<std::string> p;
    auto need = [&p](bool ok, const std::string &field, const std::string &msg) {
        if (!ok) p.push_back(field + ": " + msg);
    };
    need(s.width_m >= 2.0f && s.width_m <= 5000.0f, "width_m", "must be in [2, 5000] m");
    need(s.radio_key.empty() || parse_radio_key(s.radio_key, nullptr), "radio_key",
         "must be 32 hex digits (16 bytes), or empty for none");
    need(s.height_m >= 2.0f && s.height_m <= 5000.0f, "height_m", "must be in [2, 5000] m");
    need(s.obstacles >= 0 && s.obstacles <= 1000000, "obstacles", "must be in [0, 1000000]");
    need(s.obstacle_radius_m > 0.0f && s.obstacle_radius_m <= 10.0f, "obstacle_radius_m",
         "must be in (0, 10] m");
    need(s.gaps >= 0 && s.gaps <= 1000, "gaps", "must be in [0, 1000]");
    need(s.gap_width_m > 0.0f && s.gap_width_m <= 10.0f, "gap_width_m", "must be in (0, 10] m");
    need(s.obstacle_period_s >= 0.0f, "obstacle_period_s", "must be >= 0 (0 = static)");
    need(!s.random_sequence || s.episode_s > 0.0f, "episode_s",
         "must be > 0 when random_sequence is true");
    need(s.dirt_cell_m >= 0.01f && s.dirt_cell_m <= 0.5f, "dirt_cell_m", "must be in [0.01, 0.5] m");
    need(s.patches >= 0 && s.patches <= 100000, "patches", "must be in [0, 100000]");
    need(s.patch_radius_m > 0.0f, "patch_radius_m", "must be > 0");
    need(s.start_radius_m > 0.0f, "start_radius_m", "must be > 0");
    if (!p.empty()) return p;

    const float across = s.gap_orientation == GapOrientation::kVertical ? s.width_m : s.height_m;
    const float surface = (across - static_cast<float>(s.gaps) * s.gap_width_m) /
                          static_cast<float>(s.gaps + 1);
    if (surface < 0.8f) {
        std::ostringstream m;
        m << "gaps: " << s.gaps << " gaps of " << s.gap_width_m << " m leave surfaces of "
          << surface << " m, narrower than the 0.8 m a robot needs";
        p.push_back(m.str());
    }
    const double cell_count = static_cast<double>(s.width_m / s.dirt_cell_m) *
                              static_cast<double>(s.height_m / s.dirt_cell_m);
    if (cell_count > 4.0e8) {
        p.push_back("dirt_cell_m: the dirt field would have more than 4e8 cells; use larger cells");
    }
    if (s.start_x_m >= 0.0f && (s.start_x_m > s.width_m)) p.push_back("start_x_m: outside the arena");
    if (s.start_y_m >= 0.0f && (s.start_y_m > s.height_m)) p.push_back("start_y_m: outside the arena");
    return p;
}

std::string to_string(EnvType t)
{
    switch (t) {
    case EnvType::kEmpty: return "empty";
    case EnvType::kObstacles: return "obstacles";
    case EnvType::kGaps: return "gaps";
    case EnvType::kGapsObstacles: return "gaps_obstacles";
    }
    return "?";
}
std::string to_string(GapOrientation g) { return g == GapOrientation::kVertical ? "vertical" : "horizontal"; }
std::string to_string(DirtPattern d) { return d == DirtPattern::kUniform ? "uniform" : "patchy"; }

}  // namespace swarmhh::sim
