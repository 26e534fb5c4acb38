// Scenario files: TOML (toml++) or JSON (nlohmann/json), chosen by
// extension. Both are read into one list of (field, value) pairs checked
// against the field table below, so the two formats accept exactly the same
// fields with the same errors.
#include <toml++/toml.h>

#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <variant>

#include "env/scenario.hpp"

namespace swarmhh::sim {
namespace {

// A value as read from either format.
using Value = std::variant<bool, int64_t, double, std::string>;

const char *type_name(const Value &v)
{
    switch (v.index()) {
    case 0: return "a boolean";
    case 1: return "an integer";
    case 2: return "a number";
    default: return "a string";
    }
}

struct Field {
    enum Kind { kFloat, kInt, kBool, kEnum } kind;
    std::function<void(Scenario &, const Value &)> set;
    std::vector<std::string> choices;  // kEnum
};

std::map<std::string, Field> field_table()
{
    std::map<std::string, Field> t;
    auto f = [&t](const char *name, float Scenario::*m) {
        t[name] = {Field::kFloat, [m](Scenario &s, const Value &v) {
                       s.*m = static_cast<float>(v.index() == 1 ? static_cast<double>(std::get<int64_t>(v))
                                                                 : std::get<double>(v));
                   }, {}};
    };
    auto i = [&t](const char *name, int Scenario::*m) {
        t[name] = {Field::kInt, [m](Scenario &s, const Value &v) {
                       const int64_t x = std::get<int64_t>(v);
                       s.*m = x > 2000000000 ? 2000000000 : (x < -2000000000 ? -2000000000 : static_cast<int>(x));
                   }, {}};
    };
    f("width_m", &Scenario::width_m);
    f("height_m", &Scenario::height_m);
    i("obstacles", &Scenario::obstacles);
    f("obstacle_radius_m", &Scenario::obstacle_radius_m);
    i("gaps", &Scenario::gaps);
    f("gap_width_m", &Scenario::gap_width_m);
    f("obstacle_period_s", &Scenario::obstacle_period_s);
    f("episode_s", &Scenario::episode_s);
    f("dirt_cell_m", &Scenario::dirt_cell_m);
    i("patches", &Scenario::patches);
    f("patch_radius_m", &Scenario::patch_radius_m);
    f("start_x_m", &Scenario::start_x_m);
    f("start_y_m", &Scenario::start_y_m);
    f("start_radius_m", &Scenario::start_radius_m);
    t["random_sequence"] = {Field::kBool, [](Scenario &s, const Value &v) { s.random_sequence = std::get<bool>(v); }, {}};
    t["name"] = {Field::kEnum, [](Scenario &s, const Value &v) { s.name = std::get<std::string>(v); }, {}};
    t["gap_orientation"] = {Field::kEnum, [](Scenario &s, const Value &v) {
                                s.gap_orientation = std::get<std::string>(v) == "horizontal"
                                                        ? GapOrientation::kHorizontal
                                                        : GapOrientation::kVertical;
                            }, {"vertical", "horizontal"}};
    t["radio_key"] = {Field::kEnum, [](Scenario &s, const Value &v) { s.radio_key = std::get<std::string>(v); }, {}};
    t["physics"] = {Field::kEnum, [](Scenario &s, const Value &v) { s.physics = std::get<std::string>(v); },
                    {"box2d", "ode"}};
    t["dirt"] = {Field::kEnum, [](Scenario &s, const Value &v) {
                     s.dirt = std::get<std::string>(v) == "patchy" ? DirtPattern::kPatchy : DirtPattern::kUniform;
                 }, {"uniform", "patchy"}};
    return t;
}

std::string join(const std::vector<std::string> &v)
{
    std::string out;
    for (const auto &s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
}

// Check one value against its field; returns a problem or "".
std::string check(const Field &fd, const Value &v)
{
    switch (fd.kind) {
    case Field::kFloat:
        if (v.index() != 1 && v.index() != 2) return std::string("expected a number, got ") + type_name(v);
        return "";
    case Field::kInt:
        if (v.index() != 1) return std::string("expected an integer, got ") + type_name(v);
        return "";
    case Field::kBool:
        if (v.index() != 0) return std::string("expected true or false, got ") + type_name(v);
        return "";
    case Field::kEnum:
        if (v.index() != 3) return std::string("expected a string, got ") + type_name(v);
        if (!fd.choices.empty()) {
            for (const auto &c : fd.choices) if (c == std::get<std::string>(v)) return "";
            return "'" + std::get<std::string>(v) + "' is not one of: " + join(fd.choices);
        }
        return "";
    }
    return "";
}

using Pairs = std::vector<std::pair<std::string, Value>>;

Pairs read_toml(const std::string &path)
{
    toml::table tbl;
    try {
        tbl = toml::parse_file(path);
    } catch (const toml::parse_error &e) {
        std::ostringstream m;
        m << path << ":" << e.source().begin.line << ":" << e.source().begin.column
          << ": TOML syntax error: " << e.description();
        throw ScenarioError(m.str());
    }
    Pairs out;
    for (auto &&[k, node] : tbl) {
        const std::string key(k.str());
        if (auto b = node.as_boolean()) out.emplace_back(key, b->get());
        else if (auto n = node.as_integer()) out.emplace_back(key, n->get());
        else if (auto d = node.as_floating_point()) out.emplace_back(key, d->get());
        else if (auto s = node.as_string()) out.emplace_back(key, s->get());
        else throw ScenarioError(path + ": field '" + key + "': expected a number, boolean or string, got a " +
                                 (node.is_table() ? "table" : node.is_array() ? "array" : "date/time"));
    }
    return out;
}

Pairs read_json(const std::string &path)
{
    std::ifstream in(path);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error &e) {
        throw ScenarioError(path + ": JSON syntax error at byte " + std::to_string(e.byte) + ": " + e.what());
    }
    if (!j.is_object()) throw ScenarioError(path + ": expected a JSON object at the top level");
    Pairs out;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const auto &v = it.value();
        if (v.is_boolean()) out.emplace_back(it.key(), v.get<bool>());
        else if (v.is_number_integer()) out.emplace_back(it.key(), v.get<int64_t>());
        else if (v.is_number_float()) out.emplace_back(it.key(), v.get<double>());
        else if (v.is_string()) out.emplace_back(it.key(), v.get<std::string>());
        else throw ScenarioError(path + ": field '" + it.key() + "': expected a number, boolean or string, got " +
                                 v.type_name());
    }
    return out;
}

}  // namespace

Scenario scenario_from_file(const std::string &path)
{
    {
        std::ifstream probe(path);
        if (!probe) throw ScenarioError(path + ": cannot open scenario file");
    }
    const auto dot = path.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    Pairs pairs;
    if (ext == "toml") pairs = read_toml(path);
    else if (ext == "json") pairs = read_json(path);
    else throw ScenarioError(path + ": scenario files must end in .toml or .json");

    Scenario s;
    s.name = path;
    for (const auto &[k, v] : pairs) {
        if (k != "preset") continue;
        if (v.index() != 3) throw ScenarioError(path + ": field 'preset': expected a string, got " + type_name(v));
        try {
            s = scenario_preset(std::get<std::string>(v));
        } catch (const ScenarioError &e) {
            throw ScenarioError(path + ": field 'preset': " + e.what());
        }
    }

    const auto table = field_table();
    std::vector<std::string> problems;
    for (const auto &[k, v] : pairs) {
        if (k == "preset") continue;
        auto it = table.find(k);
        if (it == table.end()) {
            std::vector<std::string> known{"preset"};
            for (const auto &[name, _] : table) known.push_back(name);
            problems.push_back("unknown field '" + k + "' (known: " + join(known) + ")");
            continue;
        }
        const std::string why = check(it->second, v);
        if (!why.empty()) {
            problems.push_back("field '" + k + "': " + why);
            continue;
        }
        it->second.set(s, v);
    }
    for (const auto &p : scenario_problems(s)) problems.push_back("field " + p);
    if (!problems.empty()) {
        std::string msg = path + ": invalid scenario:";
        for (const auto &p : problems) msg += "\n  " + p;
        throw ScenarioError(msg);
    }
    return s;
}

}  // namespace swarmhh::sim
