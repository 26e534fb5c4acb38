// Tests of sim_host/output/replay_trace.cpp: replay.json holds the layout,
// the pillars, a dirt frame at the start, every dirt period and at the end
// that follows the dirt field (cleaned cells lighten), and a sample of the
// robots' states and gripper links every second.
#include <nlohmann/json.hpp>

#include "output/replay_trace.hpp"

#include "output_support.hpp"

using namespace out_test;
using swarmhh::sim::output::Json;
using swarmhh::sim::output::ReplayTrace;
using swarmhh::sim::output::ReplayTraceConfig;

namespace {

// The bytes of a frame's base64 data.
std::vector<uint8_t> unbase64(const std::string &s)
{
    auto v = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        return c == '+' ? 62 : c == '/' ? 63 : -1;
    };
    std::vector<uint8_t> out;
    uint32_t acc = 0;
    int bits = 0;
    for (char c : s) {
        const int d = v(c);
        if (d < 0) continue;  // '=' padding
        acc = (acc << 6) | static_cast<uint32_t>(d);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<uint8_t>((acc >> bits) & 0xFFu));
        }
    }
    return out;
}

double mean(const std::vector<uint8_t> &b)
{
    double s = 0.0;
    for (uint8_t x : b) s += x;
    return b.empty() ? 0.0 : s / static_cast<double>(b.size());
}

}  // namespace

static void test_the_trace_holds_layout_pillars_dirt_frames_and_samples(void **)
{
    ScratchDir dir;
    SimConfig c = quiet_config("obstacles", 3, 25.0);
    Simulation sim(c);
    ReplayTraceConfig rc;
    rc.dirt_period_s = 10.0;
    rc.dirt_px = 80;
    ReplayTrace trace(dir.str(), rc);
    sim.add_observer(&trace);
    sim.run();

    const Json j = Json::parse(read_file(dir / "replay.json"));
    assert_string_equal(j["format"].get<std::string>().c_str(), "swarmhh-replay-trace 1");
    assert_near(j["arena"]["width_m"].get<double>(), sim.layout().width_m, 1e-6);
    assert_int_equal(j["obstacles"].size(), 1);  // pillars that never move: once, at the start
    assert_int_equal(j["obstacles"][0]["centres"].size(), sim.layout().obstacles.size());
    assert_true(!sim.layout().obstacles.empty());
    // Frames at 0, 10, 20 s and the end (25 s), each at most 80 cells on its longer side.
    const Json &d = j["dirt"];
    assert_int_equal(d.size(), 4);
    const double times[] = {0.0, 10.0, 20.0, 25.0};
    for (size_t k = 0; k < 4; ++k) {
        assert_near(d[k]["t_s"].get<double>(), times[k], 1e-9);
        const int w = d[k]["w"].get<int>(), h = d[k]["h"].get<int>();
        assert_true(std::max(w, h) <= 80 && std::max(w, h) >= 40);
        assert_int_equal(unbase64(d[k]["data"].get<std::string>()).size(), static_cast<size_t>(w * h));
    }
    // The robots clean: the map's mean density falls, and the last frame is the field now.
    const std::vector<uint8_t> first = unbase64(d[0]["data"].get<std::string>());
    const std::vector<uint8_t> last = unbase64(d[3]["data"].get<std::string>());
    assert_true(mean(last) < mean(first));
    assert_string_equal(d[3]["data"].get<std::string>().c_str(),
                        ReplayTrace::dirt_frame(sim, 80)["data"].get<std::string>().c_str());
    // A sample at the start and every second: 26, each robot running, no links.
    assert_int_equal(j["samples"].size(), 26);
    for (const Json &s : j["samples"]) {
        assert_int_equal(s["state"].size(), 3);
        assert_string_equal(s["state"][0].get<std::string>().c_str(), "running");
        assert_int_equal(s["links"].size(), 0);  // exploring robots never grip
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_trace_holds_layout_pillars_dirt_frames_and_samples),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
