// hal_ops_t trampolines from the firmware's C calls to HalSimBackend.
#include "hal_sim.hpp"

namespace swarmhh::sim {
namespace {

HalSimBackend *be(void *ctx) { return static_cast<HalSimBackend *>(ctx); }

const hal_ops_t kSimOps = {
    [](void *c) { return be(c)->hal_robot_id(); },
    [](void *c, float l, float r) { be(c)->hal_motor_set(l, r); },
    [](void *c, float p[HAL_IR_COUNT]) { be(c)->hal_ir_read(p); },
    [](void *c, hal_gap_sensor_t w) { return be(c)->hal_gap_read(w); },
    [](void *c, float d[HAL_DIRT_COUNT]) { be(c)->hal_dirt_read(d); },
    [](void *c) { return be(c)->hal_gripper_connect(); },
    [](void *c) { be(c)->hal_gripper_disconnect(); },
    [](void *c) { return be(c)->hal_gripper_state(); },
    [](void *c) { return be(c)->hal_gripper_camera(); },
    [](void *c, hal_led_t led) { be(c)->hal_led_set(led); },
    [](void *c, hal_radio_channel_t ch, const uint8_t *f, size_t n) { return be(c)->hal_radio_send(ch, f, n); },
    [](void *c, hal_radio_channel_t ch, uint8_t *b, size_t cap) { return be(c)->hal_radio_receive(ch, b, cap); },
    [](void *c) { return be(c)->hal_gps_read(); },
    [](void *c) { return be(c)->hal_compass_read(); },
    [](void *c) { return be(c)->hal_clock_ms(); },
    [](void *c) { return be(c)->hal_random_u32(); },
    [](void *c, uint8_t t, const uint8_t *p, size_t n) { be(c)->hal_telemetry(t, p, n); },
    [](void *c) { return be(c)->hal_host_choice(); },
    [](void *c, uint8_t *b, size_t cap) { return be(c)->hal_model_receive(b, cap); },
    [](void *c, uint8_t k[HAL_RADIO_KEY_SIZE]) { return be(c)->hal_radio_key(k); },
};

}  // namespace

hal_t hal_sim_bind(HalSimBackend *backend)
{
    hal_t h;
    h.ops = &kSimOps;
    h.ctx = backend;
    return h;
}

}  // namespace swarmhh::sim
