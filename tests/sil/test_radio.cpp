// SIL: the radio channel carries frames between robots' HALs with the
// configured loss and range, and counts every drop by cause.
#include "sil_support.hpp"

using namespace sil;

namespace {

// Robot 0 broadcasts one frame per tick; the others count what arrives.
struct Broadcast {
    std::vector<int> received;
    explicit Broadcast(Simulation &s)
        : received(static_cast<size_t>(s.robot_count()), 0)
    {
        s.set_script(0, [](const hal_t *hal, uint64_t tick) {
            uint8_t frame[40] = {0};
            frame[0] = static_cast<uint8_t>(tick);
            hal_radio_send(hal, HAL_RADIO_HH, frame, sizeof frame);
        });
        for (int i = 1; i < s.robot_count(); ++i) {
            s.set_script(i, [this, i](const hal_t *hal, uint64_t) {
                uint8_t buf[HAL_RADIO_FRAME_MAX];
                while (hal_radio_receive(hal, HAL_RADIO_HH, buf, sizeof buf) > 0) received[static_cast<size_t>(i)]++;
                assert_int_equal(hal_radio_receive(hal, HAL_RADIO_CONTROL, buf, sizeof buf), 0);
            });
        }
    }
};

}  // namespace

static void test_loss_probability_drops_that_share_of_frames(void **)
{
    SimConfig c = quiet_config("empty_small", 2, 100.0);
    c.controller = "none";
    c.radio.loss_prob = 0.2f;
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}, {{5.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    Broadcast b(s);
    run_until(s, 100.0);
    const double sent = static_cast<double>(s.radio().stats().sent);
    assert_true(sent >= 1999);
    const double lost = static_cast<double>(s.radio().stats().dropped[static_cast<size_t>(RadioDrop::kLoss)]);
    // 2000 Bernoulli(0.2) draws: sd 0.009; 4 sd tolerance.
    assert_float_equal(lost / sent, 0.2, 0.036);
    // Every frame was either received or lost (the last may still be in flight).
    const double accounted = static_cast<double>(b.received[1]) + lost;
    assert_true(accounted >= sent - 1.0 && accounted <= sent);
}

static void test_frames_reach_robots_in_range_and_not_beyond(void **)
{
    SimConfig c = quiet_config("empty_small", 3, 20.0);
    c.controller = "none";
    c.radio.range_m = 2.0f;
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}, {{3.5f, 4.0f}, 0.0f}, {{5.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    Broadcast b(s);
    run_until(s, 20.0);
    const int sent = static_cast<int>(s.radio().stats().sent);
    assert_true(b.received[1] >= sent - 1);  // 1.5 m: all but the one still in flight
    assert_int_equal(b.received[2], 0);      // 3 m: none
    assert_true(s.radio().stats().dropped[static_cast<size_t>(RadioDrop::kRange)] >= static_cast<uint64_t>(sent - 1));
    assert_int_equal(s.radio().stats().dropped[static_cast<size_t>(RadioDrop::kLoss)], 0);
}

static void test_bandwidth_limit_refuses_and_counts_excess_frames(void **)
{
    SimConfig c = quiet_config("empty_small", 2, 10.0);
    c.controller = "none";
    c.radio.bandwidth_Bps = 400;  // 10 frames of 40 B per second; we send 20
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}, {{3.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    Broadcast b(s);
    run_until(s, 10.0);
    const uint64_t refused = s.radio().stats().dropped[static_cast<size_t>(RadioDrop::kBandwidth)];
    assert_true(refused > 80 && refused < 120);   // about half of 200
    assert_true(b.received[1] > 80 && b.received[1] < 130);
}

static void test_latency_delays_delivery(void **)
{
    SimConfig c = quiet_config("empty_small", 2, 2.0);
    c.controller = "none";
    c.radio.latency_ms = 500;
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}, {{3.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    Broadcast b(s);
    run_until(s, 0.5);
    assert_int_equal(b.received[1], 0);
    run_until(s, 1.0);
    assert_true(b.received[1] >= 8);
}

static void test_a_fallen_robot_receives_nothing_and_the_drop_is_counted(void **)
{
    SimConfig c = narrow_gaps_config(2, 10.0);
    c.controller = "none";
    c.start_poses = {{{0.4f, 2.0f}, 0.0f}, {{0.9f, 5.0f}, 0.0f}};
    Simulation s(c);
    Broadcast b(s);
    s.set_script(1, constant_wheels(kVmaxWheel, kVmaxWheel));  // drives into the gap
    run_until(s, 10.0);
    assert_true(s.robot(1).fallen());
    assert_true(s.radio().stats().dropped[static_cast<size_t>(RadioDrop::kReceiverGone)] > 100);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_loss_probability_drops_that_share_of_frames),
        cmocka_unit_test(test_frames_reach_robots_in_range_and_not_beyond),
        cmocka_unit_test(test_bandwidth_limit_refuses_and_counts_excess_frames),
        cmocka_unit_test(test_latency_delays_delivery),
        cmocka_unit_test(test_a_fallen_robot_receives_nothing_and_the_drop_is_counted),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
