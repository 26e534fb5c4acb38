// SIL: scenario files, TOML and JSON; each class of bad file is rejected
// with a message naming the file, the field and the problem.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "sil_support.hpp"  // after <fstream>: cmocka defines a fail() macro

using namespace sil;

namespace {

std::string write(const std::string &name, const std::string &text)
{
    const std::string path = std::string(SIL_TMP_DIR) + "/" + name;
    std::ofstream(path) << text;
    return path;
}

// The ScenarioError message for `path`, or "" if it loaded.
std::string error_of(const std::string &path)
{
    try {
        scenario_from_file(path);
    } catch (const ScenarioError &e) {
        return e.what();
    }
    return "";
}

void expect_error(const std::string &path, std::initializer_list<const char *> parts)
{
    const std::string msg = error_of(path);
    if (msg.empty()) fail_msg("%s loaded but should not", path.c_str());
    for (const char *p : parts) {
        if (msg.find(p) == std::string::npos) fail_msg("message for %s lacks '%s': %s", path.c_str(), p, msg.c_str());
    }
}

}  // namespace

static void test_toml_and_json_files_load_the_same_scenario(void **)
{
    const Scenario t = scenario_from_file(write("ok.toml", "preset = \"gaps\"\nwidth_m = 10.0\nobstacles = 3\ndirt = \"patchy\"\n"));
    const Scenario j = scenario_from_file(write("ok.json", R"({"preset": "gaps", "width_m": 10, "obstacles": 3, "dirt": "patchy"})"));
    assert_int_equal(t.gaps, 4);  // from the preset
    assert_float_equal(t.width_m, 10.0f, 0.0f);
    assert_int_equal(t.obstacles, 3);
    assert_int_equal(static_cast<int>(t.dirt), static_cast<int>(DirtPattern::kPatchy));
    assert_int_equal(j.gaps, t.gaps);
    assert_float_equal(j.width_m, t.width_m, 0.0f);
    assert_int_equal(j.obstacles, t.obstacles);
}

static void test_each_class_of_bad_file_is_rejected_with_its_field(void **)
{
    expect_error(write("unknown.toml", "gapz = 4\n"), {"unknown.toml", "unknown field 'gapz'"});
    expect_error(write("type.toml", "gaps = \"four\"\n"), {"type.toml", "field 'gaps'", "expected an integer"});
    expect_error(write("range.json", R"({"width_m": -3})"), {"range.json", "width_m", "must be in"});
    expect_error(write("enum.toml", "dirt = \"muddy\"\n"), {"enum.toml", "field 'dirt'", "'muddy' is not one of"});
    expect_error(write("syntax.toml", "gaps = = 4\n"), {"syntax.toml:1:", "TOML syntax error"});
    expect_error(write("syntax.json", "{\"gaps\": 4,,}"), {"syntax.json", "JSON syntax error"});
    expect_error(write("preset.toml", "preset = \"moon\"\n"), {"preset.toml", "field 'preset'", "unknown scenario preset 'moon'"});
    expect_error(write("narrow.toml", "gaps = 9\n"), {"narrow.toml", "gaps", "narrower than"});
    expect_error(write("nested.json", R"({"gaps": [1, 2]})"), {"nested.json", "field 'gaps'", "array"});
    expect_error(write("toplevel.json", "[1, 2]"), {"toplevel.json", "JSON object"});
    expect_error(write("scenario.yaml", "gaps: 4\n"), {"scenario.yaml", ".toml or .json"});
    expect_error(std::string(SIL_TMP_DIR) + "/missing.toml", {"missing.toml", "cannot open"});
}

static void test_a_radio_key_is_32_hex_digits_in_a_file_and_reaches_every_robot(void **)
{
    const Scenario k = scenario_from_file(write("key.toml", "radio_key = \"000102030405060708090A0B0C0D0E0F\"\n"));
    assert_string_equal(k.radio_key.c_str(), "000102030405060708090A0B0C0D0E0F");
    assert_true(scenario_from_file(write("nokey.toml", "gaps = 4\n")).radio_key.empty());  // default: none
    expect_error(write("shortkey.toml", "radio_key = \"0011\"\n"), {"shortkey.toml", "radio_key", "32 hex digits"});
    expect_error(write("hexkey.json", R"({"radio_key": "zz0102030405060708090a0b0c0d0e0f"})"),
                 {"hexkey.json", "radio_key", "32 hex digits"});
    uint8_t key[16];
    assert_true(parse_radio_key(k.radio_key, key));
    for (uint8_t i = 0; i < 16; ++i) assert_int_equal(key[i], i);
    // Every robot's firmware holds it (and so frames v2).
    SimConfig c = quiet_config("empty_small", 3, 1.0);
    c.scenario.radio_key = k.radio_key;
    c.controller = "fixed:exploring";
    Simulation s(c);
    for (int i = 0; i < s.robot_count(); ++i) {
        assert_true(s.robot(i).firmware()->radio_auth);
        assert_memory_equal(s.robot(i).firmware()->radio_key.bytes, key, sizeof key);
    }
}

static void test_a_layout_that_cannot_hold_its_obstacles_stops_before_running(void **)
{
    SimConfig c = quiet_config("empty_small", 5, 10.0);
    c.scenario = scenario_from_file(write("crowded.toml", "obstacles = 200\n"));  // 8 m × 8 m
    try {
        Simulation s(c);
        fail_msg("a crowded layout was accepted");
    } catch (const ScenarioError &e) {
        assert_non_null(strstr(e.what(), "obstacles: only"));
    }
}

static void test_unknown_preset_and_bad_config_are_rejected(void **)
{
    try {
        scenario_preset("moon");
        fail_msg("unknown preset accepted");
    } catch (const ScenarioError &e) {
        assert_non_null(strstr(e.what(), "known: empty, empty_small, obstacles"));
    }
    SimConfig c = quiet_config("empty_small", 0, -1.0);
    c.controller = "fixed:teleporting";
    try {
        Simulation s(c);
        fail_msg("bad config accepted");
    } catch (const std::invalid_argument &e) {
        assert_non_null(strstr(e.what(), "robots:"));
        assert_non_null(strstr(e.what(), "seconds:"));
        assert_non_null(strstr(e.what(), "no heuristic named 'teleporting'"));
    }
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_toml_and_json_files_load_the_same_scenario),
        cmocka_unit_test(test_each_class_of_bad_file_is_rejected_with_its_field),
        cmocka_unit_test(test_a_radio_key_is_32_hex_digits_in_a_file_and_reaches_every_robot),
        cmocka_unit_test(test_a_layout_that_cannot_hold_its_obstacles_stops_before_running),
        cmocka_unit_test(test_unknown_preset_and_bad_config_are_rejected),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
