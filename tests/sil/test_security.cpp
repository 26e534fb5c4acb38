// SIL: authenticated radio (docs/security.md) through the real firmware. A
// keyed swarm runs as it runs without a key (its robots hear each other and
// decide together), and an outsider without the key never changes a
// decision: forged FINALs (v1, and v2 under a guessed key) and replays of
// overheard frames are all dropped, counted as bad_mac and replayed, and
// every robot runs, tick for tick, what it runs with nobody attacking. The
// same outsider against a swarm without a key does take its decisions,
// so the test can tell a defended swarm from an undefended one.
#include "sil_support.hpp"

#include "swarmhh/proto/payload.h"

using namespace sil;

namespace {

const char *kKey = "00112233445566778899aabbccddeeff";
const char *kSet = "exploring,flocking,circling,raster_h,raster_v,neighbourhood";

SimConfig mab_config(bool key, bool outsider)
{
    SimConfig c = quiet_config("empty_small", 5, 400.0, 3);
    c.noise = SensorNoise{};
    c.scenario.width_m = c.scenario.height_m = 12.0f;
    c.controller = std::string("mab:rw:vote:") + kSet;
    if (key) c.scenario.radio_key = kKey;
    if (outsider) {
        std::string why;
        assert_true(parse_attacker("outsider:20", c.attacker, why));
    }
    return c;
}

// Every robot's running heuristic at every tick (the firmware's telemetry).
std::vector<int> heuristics_per_tick(Simulation &s)
{
    std::vector<int> h;
    while (s.ticks() < s.total_ticks()) {
        s.tick();
        for (int i = 0; i < s.robot_count(); ++i) h.push_back(s.robot(i).mind().heuristic);
    }
    return h;
}

// Ticks at which any robot runs `heuristic`, of all robot-ticks.
double share_running(const std::vector<int> &h, int heuristic)
{
    size_t n = 0;
    for (int x : h) n += x == heuristic ? 1u : 0u;
    return static_cast<double>(n) / static_cast<double>(h.size());
}

void test_a_keyed_swarm_decides_together_and_refuses_nothing(void **)
{
    Simulation s(mab_config(true, false));
    const std::vector<int> h = heuristics_per_tick(s);
    uint64_t rejected = 0;
    for (int i = 0; i < s.robot_count(); ++i) {
        rejected += s.robot(i).mind().radio_rx.rejected;
        assert_true(s.radio().stats_of(i).delivered > 0);
    }
    assert_int_equal(rejected, 0);
    // At the end every robot runs the one heuristic the group agreed on.
    const int h0 = s.robot(0).mind().heuristic;
    for (int i = 1; i < s.robot_count(); ++i) assert_int_equal(s.robot(i).mind().heuristic, h0);
}

void test_the_outsider_never_changes_a_decision(void **)
{
    Simulation clean(mab_config(true, false));
    Simulation attacked(mab_config(true, true));
    const std::vector<int> want = heuristics_per_tick(clean);
    const std::vector<int> got = heuristics_per_tick(attacked);
    assert_true(attacked.attacker() != nullptr);
    assert_true(attacked.attacker()->sent() >= 20u * 390u);  // 20 frames/s for the run
    assert_true(want == got);  // every robot, every tick
    uint64_t bad_mac = 0, replayed = 0, rejected = 0;
    for (int i = 0; i < attacked.robot_count(); ++i) {
        const RadioRxMind &rx = attacked.robot(i).mind().radio_rx;
        bad_mac += rx.by_status[PROTO_FRAME_ERR_BAD_MAC];
        replayed += rx.by_status[PROTO_FRAME_ERR_REPLAYED];
        rejected += rx.rejected;
    }
    assert_true(bad_mac > 0);
    assert_true(replayed > 0);
    assert_int_equal(rejected, bad_mac + replayed);  // nothing else went wrong
    // Every frame it sent reached every robot and was refused (the last
    // tick's may still be in the air).
    const uint64_t heard = attacked.attacker()->sent() * static_cast<uint64_t>(attacked.robot_count());
    assert_true(rejected + 5u * 2u >= heard);
    assert_true(rejected <= heard);
}

void test_without_a_key_the_same_outsider_takes_the_decisions(void **)
{
    Simulation clean(mab_config(false, false));
    Simulation attacked(mab_config(false, true));
    const std::vector<int> want = heuristics_per_tick(clean);
    const std::vector<int> got = heuristics_per_tick(attacked);
    assert_true(want != got);
    // The forged FINAL's heuristic (circling) runs far more often.
    assert_true(share_running(got, BHV_CIRCLING) > share_running(want, BHV_CIRCLING) + 0.2);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_keyed_swarm_decides_together_and_refuses_nothing),
        cmocka_unit_test(test_the_outsider_never_changes_a_decision),
        cmocka_unit_test(test_without_a_key_the_same_outsider_takes_the_decisions),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
