// The simulator's HAL: binds hal_ops_t to one simulated robot. Every call
// forwards to a HalSimBackend the simulator implements per robot, so the
// firmware sees exactly the contract of hal.h and nothing of the simulator
// (DESIGN.md invariant 8).
#pragma once

#include "swarmhh/hal/hal.h"

namespace swarmhh::sim {

class HalSimBackend {
public:
    virtual ~HalSimBackend() = default;
    virtual uint16_t hal_robot_id() = 0;
    virtual void hal_motor_set(float left_radps, float right_radps) = 0;
    virtual void hal_ir_read(float proximity[HAL_IR_COUNT]) = 0;
    virtual bool hal_gap_read(hal_gap_sensor_t which) = 0;
    virtual void hal_dirt_read(float dirt[HAL_DIRT_COUNT]) = 0;
    virtual hal_status_t hal_gripper_connect() = 0;
    virtual void hal_gripper_disconnect() = 0;
    virtual hal_gripper_state_t hal_gripper_state() = 0;
    virtual hal_led_t hal_gripper_camera() = 0;
    virtual void hal_led_set(hal_led_t colour) = 0;
    virtual hal_status_t hal_radio_send(hal_radio_channel_t channel, const uint8_t *frame, size_t len) = 0;
    virtual size_t hal_radio_receive(hal_radio_channel_t channel, uint8_t *buf, size_t cap) = 0;
    virtual hal_position_t hal_gps_read() = 0;
    virtual float hal_compass_read() = 0;
    virtual uint32_t hal_clock_ms() = 0;
    virtual uint32_t hal_random_u32() = 0;
    virtual void hal_telemetry(uint8_t type_id, const uint8_t *payload, size_t len) = 0;
    virtual int32_t hal_host_choice() = 0;
    virtual size_t hal_model_receive(uint8_t *buf, size_t cap) = 0;
    virtual bool hal_radio_key(uint8_t key[HAL_RADIO_KEY_SIZE]) = 0;
};

// A hal_t whose calls reach `backend` (which must outlive it).
hal_t hal_sim_bind(HalSimBackend *backend);

}  // namespace swarmhh::sim
