// Tests of sim_host/output/telemetry_log.cpp: the LCM log holds every
// telemetry message of a run, on its channel, stamped with simulated time,
// and reads back with LCM's own eventlog reader.
#include <lcm/eventlog.h>
#include <lcm/lcm.h>
#include <sys/time.h>

#include <map>

#include "output/telemetry_log.hpp"

#include "output_support.hpp"

using namespace out_test;
using swarmhh::sim::output::TelemetryLog;
using swarmhh::sim::output::telemetry_channel;

namespace {

struct Sent {
    uint64_t now_us;
    uint8_t type;
    std::vector<uint8_t> bytes;
};

// What the simulation handed to observers, in order.
struct TelemetryRecorder : RunObserver {
    std::vector<Sent> sent;
    void on_telemetry(const Simulation &s, int, uint8_t type, const uint8_t *p, size_t len) override
    {
        sent.push_back({s.now_us(), type, std::vector<uint8_t>(p, p + len)});
    }
};

struct Event {
    int64_t timestamp;
    std::string channel;
    std::vector<uint8_t> data;
};

std::vector<Event> read_log(const std::string &path)
{
    lcm_eventlog_t *log = lcm_eventlog_create(path.c_str(), "r");
    if (log == nullptr) fail_msg("cannot open %s", path.c_str());
    std::vector<Event> out;
    while (lcm_eventlog_event_t *ev = lcm_eventlog_read_next_event(log)) {
        const auto *d = static_cast<const uint8_t *>(ev->data);
        out.push_back({ev->timestamp, std::string(ev->channel, static_cast<size_t>(ev->channellen)),
                       std::vector<uint8_t>(d, d + ev->datalen)});
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(log);
    return out;
}

proto_type_t type_of_channel(const std::string &ch)
{
    for (int t = 0; t < PROTO_TYPE_COUNT; ++t) {
        const char *c = telemetry_channel(static_cast<uint8_t>(t));
        if (c != nullptr && ch == c) return static_cast<proto_type_t>(t);
    }
    return PROTO_TYPE_COUNT;
}

}  // namespace

static void test_every_message_is_logged_in_order_on_its_channel_at_sim_time(void **)
{
    ScratchDir dir;
    SimConfig c = quiet_config("empty_small", 3, 100.0);
    Simulation sim(c);
    TelemetryLog log(dir.str());
    TelemetryRecorder rec;
    sim.add_observer(&log);
    sim.add_observer(&rec);
    sim.run();

    const auto events = read_log(dir / "telemetry.lcmlog");
    assert_int_equal(events.size(), rec.sent.size());
    assert_int_equal(log.events_written(), events.size());
    std::map<std::string, int> count;
    int64_t last = 0;
    for (size_t k = 0; k < events.size(); ++k) {
        const Event &e = events[k];
        assert_string_equal(e.channel.c_str(), telemetry_channel(rec.sent[k].type));
        assert_true(e.data == rec.sent[k].bytes);  // the LCM-encoded payload, unchanged
        assert_int_equal(e.timestamp, static_cast<int64_t>(rec.sent[k].now_us));
        assert_true(e.timestamp >= last);  // non-decreasing
        last = e.timestamp;
        count[e.channel]++;

        // Every payload decodes as its channel's type, and the robot's own
        // clock in it agrees with the log's timestamp.
        proto_msg_t m;
        const proto_type_t type = type_of_channel(e.channel);
        assert_int_equal(proto_payload_decode(type, e.data.data(), e.data.size(), &m), PROTO_FRAME_OK);
        int64_t time_ms = -1;
        int robot_id = 0;
        switch (type) {
        case PROTO_TYPE_ROBOT_POSE: time_ms = m.robot_pose.time_ms; robot_id = m.robot_pose.robot_id; break;
        case PROTO_TYPE_ROBOT_LED: time_ms = m.robot_led.time_ms; robot_id = m.robot_led.robot_id; break;
        case PROTO_TYPE_ROBOT_HEURISTIC: time_ms = m.robot_heuristic.time_ms; robot_id = m.robot_heuristic.robot_id; break;
        case PROTO_TYPE_INTERVAL_REWARD: time_ms = m.interval_reward.time_ms; robot_id = m.interval_reward.robot_id; break;
        default: fail_msg("unexpected channel %s", e.channel.c_str());
        }
        assert_int_equal(time_ms, e.timestamp / 1000);
        assert_in_range(robot_id, 1, 3);
    }
    // Simulated time from epoch 0, not the wall clock.
    assert_int_equal(events.front().timestamp, 0);
    assert_int_equal(events.back().timestamp, 100000000);
    // Poses: every robot at t = 0 and every pose_log_period_s (1 s) after.
    assert_int_equal(count["SWARMHH_POSE"], 3 * (100 / 1 + 1));
    // Rewards: each robot's firmware closes its 40 s intervals at 40 and 80 s.
    assert_int_equal(count["SWARMHH_REWARD"], 3 * 2);
    // Heuristic: at robot_init (t = 0), then with every reward.
    assert_int_equal(count["SWARMHH_HEURISTIC"], 3 * (1 + 2));
    assert_string_equal(events[0].channel.c_str(), "SWARMHH_HEURISTIC");  // robot_init reports first
    assert_int_equal(count.size(), 3);  // no LED changes under Exploring
}

static void test_channels_are_named_for_telemetry_types_only(void **)
{
    assert_string_equal(telemetry_channel(PROTO_TYPE_ROBOT_POSE), "SWARMHH_POSE");
    assert_string_equal(telemetry_channel(PROTO_TYPE_ROBOT_LED), "SWARMHH_LED");
    assert_string_equal(telemetry_channel(PROTO_TYPE_ROBOT_HEURISTIC), "SWARMHH_HEURISTIC");
    assert_string_equal(telemetry_channel(PROTO_TYPE_INTERVAL_REWARD), "SWARMHH_REWARD");
    for (unsigned t = 0; t < PROTO_TYPE_RADIO_COUNT; ++t) assert_null(telemetry_channel(static_cast<uint8_t>(t)));
    assert_null(telemetry_channel(PROTO_TYPE_COUNT));
}

static void test_led_changes_are_logged(void **)
{
    ScratchDir dir;
    SimConfig c = quiet_config("empty_small", 1, 3.0);
    c.controller = "none";
    Simulation sim(c);
    sim.set_script(0, [](const hal_t *hal, uint64_t tick) {
        if (tick == 10) hal_led_set(hal, HAL_LED_GREEN);
        if (tick == 20) hal_led_set(hal, HAL_LED_RED);
    });
    TelemetryLog log(dir.str());
    sim.add_observer(&log);
    sim.run();
    std::vector<int> colours;
    for (const Event &e : read_log(dir / "telemetry.lcmlog")) {
        if (e.channel != "SWARMHH_LED") continue;
        proto_msg_t m;
        assert_int_equal(proto_payload_decode(PROTO_TYPE_ROBOT_LED, e.data.data(), e.data.size(), &m), PROTO_FRAME_OK);
        colours.push_back(m.robot_led.colour);
        assert_int_equal(e.timestamp, (colours.size() == 1 ? 10 : 20) * 50000);  // tick × 50 ms
    }
    assert_true(colours == std::vector<int>({HAL_LED_GREEN, HAL_LED_RED}));
}

static void test_the_log_appears_only_when_the_run_finishes(void **)
{
    ScratchDir dir;
    {
        Simulation sim(quiet_config("empty_small", 2, 20.0));
        TelemetryLog log(dir.str());
        sim.add_observer(&log);
        run_until(sim, 5.0);
        assert_false(exists(dir / "telemetry.lcmlog"));
        assert_true(exists(dir / ".telemetry.lcmlog.partial"));
    }
    assert_int_equal(list_dir(dir.str()).size(), 0);  // abandoned: nothing left
}

// The premise of the design: LCM's own file:// provider stamps events with
// the wall clock, so a log written through it could not be reproducible.
// If a future LCM stops doing so, this fails and the header's reasoning
// should be revisited.
static void test_lcm_file_provider_stamps_the_wall_clock(void **)
{
    ScratchDir dir;
    const std::string path = dir / "wall.lcmlog";
    struct timeval before;
    gettimeofday(&before, nullptr);
    lcm_t *lcm = lcm_create(("file://" + path + "?mode=w").c_str());
    assert_non_null(lcm);
    const uint8_t data[4] = {1, 2, 3, 4};
    assert_int_equal(lcm_publish(lcm, "X", data, sizeof data), 0);
    lcm_destroy(lcm);
    const auto events = read_log(path);
    assert_int_equal(events.size(), 1);
    const int64_t before_us = static_cast<int64_t>(before.tv_sec) * 1000000 + before.tv_usec;
    assert_true(events[0].timestamp >= before_us);
    assert_true(events[0].timestamp < before_us + 60 * 1000000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_message_is_logged_in_order_on_its_channel_at_sim_time),
        cmocka_unit_test(test_channels_are_named_for_telemetry_types_only),
        cmocka_unit_test(test_led_changes_are_logged),
        cmocka_unit_test(test_the_log_appears_only_when_the_run_finishes),
        cmocka_unit_test(test_lcm_file_provider_stamps_the_wall_clock),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
