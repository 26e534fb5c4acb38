// Deterministic text for numbers and names in every output file: fixed
// significant digits through snprintf in the "C" locale, so two runs with
// the same inputs write byte-identical files (DESIGN.md invariant 4).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace swarmhh::sim::output {

using Json = nlohmann::ordered_json;  // keys keep the order they are written in

// Significant digits: a double is written to 9 (sub-millimetre on a 5 km
// arena, well past what the models resolve); a float to 7, what it holds.
constexpr int kDoubleDigits = 9;
constexpr int kFloatDigits = 7;

// "%.9g" / "%.7g"; "nan", "inf" and "-inf" for non-finite values.
std::string fmt_double(double v);
std::string fmt_float(float v);

// The same values as JSON numbers: the shortest decimal that reads back as
// the rounded value, so 0.67f is written 0.67, not 0.6700000166893005.
// Non-finite values become null (JSON has no NaN).
Json json_double(double v);
Json json_float(float v);

// A heuristic index as the firmware names it (bhv_name), the index itself
// if the firmware has no name for it, and "none" for -1.
std::string heuristic_label(int heuristic);

// The thesis's unit area: the most one robot cleans in a 40 s interval at
// 0.0745 m²/s (§4.5.2: 2.98 m² "which for simplicity, we define as one unit
// area").
constexpr double kUnitArea_m2 = 2.98;

}  // namespace swarmhh::sim::output
