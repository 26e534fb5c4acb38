// Deterministic number formatting for the output files.
#include "output/format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

extern "C" {
#include "behaviours/heuristic.h"
}

namespace swarmhh::sim::output {
namespace {

std::string fmt_digits(double v, int digits)
{
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

Json json_digits(double v, int digits)
{
    if (!std::isfinite(v)) return nullptr;
    // nlohmann writes the shortest text that reads back as this double; the
    // double is the rounded decimal, so the text is that decimal.
    return std::strtod(fmt_digits(v, digits).c_str(), nullptr);
}

}  // namespace

std::string fmt_double(double v) { return fmt_digits(v, kDoubleDigits); }
std::string fmt_float(float v) { return fmt_digits(static_cast<double>(v), kFloatDigits); }
Json json_double(double v) { return json_digits(v, kDoubleDigits); }
Json json_float(float v) { return json_digits(static_cast<double>(v), kFloatDigits); }

std::string heuristic_label(int heuristic)
{
    if (heuristic < 0) return "none";
    const char *name = heuristic < static_cast<int>(BHV_COUNT) ? bhv_name(static_cast<bhv_id_t>(heuristic)) : nullptr;
    return name != nullptr ? name : std::to_string(heuristic);
}

}  // namespace swarmhh::sim::output
