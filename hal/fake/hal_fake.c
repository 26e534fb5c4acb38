/* The fake HAL's implementation of hal_ops_t over a hal_fake_t. */
#include "hal_fake.h"

#include <string.h>

static hal_fake_t *as_fake(void *ctx) { return (hal_fake_t *)ctx; }

static uint16_t fake_robot_id(void *ctx) { return as_fake(ctx)->robot_id; }

static void fake_motor_set(void *ctx, float left_radps, float right_radps)
{
    hal_fake_t *f = as_fake(ctx);
    if (f->motor_count >= HAL_FAKE_LOG_MAX) {
        f->motor_dropped++;
        return;
    }
    f->motor[f->motor_count++] = (hal_fake_motor_cmd_t){ f->now_ms, left_radps, right_radps };
}

static void fake_ir_read(void *ctx, float proximity[HAL_IR_COUNT])
{
    memcpy(proximity, as_fake(ctx)->ir, sizeof as_fake(ctx)->ir);
}

static bool fake_gap_read(void *ctx, hal_gap_sensor_t which)
{
    return which < HAL_GAP_COUNT && as_fake(ctx)->gap[which];
}

static void fake_dirt_read(void *ctx, float dirt[HAL_DIRT_COUNT])
{
    memcpy(dirt, as_fake(ctx)->dirt, sizeof as_fake(ctx)->dirt);
}

static hal_status_t fake_gripper_connect(void *ctx)
{
    hal_fake_t *f = as_fake(ctx);
    f->connect_calls++;
    if (f->gripper == HAL_GRIPPER_CONNECTED) {
        return HAL_ERR_BUSY;
    }
    if (f->connect_result == HAL_OK) {
        f->gripper = HAL_GRIPPER_CONNECTED;
    }
    return f->connect_result;
}

static void fake_gripper_disconnect(void *ctx)
{
    hal_fake_t *f = as_fake(ctx);
    f->disconnect_calls++;
    f->gripper = HAL_GRIPPER_OPEN;
}

static hal_gripper_state_t fake_gripper_state(void *ctx) { return as_fake(ctx)->gripper; }
static hal_led_t fake_gripper_camera(void *ctx) { return as_fake(ctx)->camera; }

static void fake_led_set(void *ctx, hal_led_t colour)
{
    hal_fake_t *f = as_fake(ctx);
    f->led = colour;
    if (f->led_count < HAL_FAKE_LOG_MAX) {
        f->led_history[f->led_count++] = colour;
    }
}

static hal_status_t fake_radio_send(void *ctx, hal_radio_channel_t channel,
                                    const uint8_t *frame, size_t len)
{
    hal_fake_t *f = as_fake(ctx);
    if (channel >= HAL_RADIO_CHANNEL_COUNT || frame == NULL || len == 0u ||
        len > HAL_RADIO_FRAME_MAX) {
        f->sent_rejected++;
        return HAL_ERR_INVALID;
    }
    if (f->sent_count >= f->radio_tx_capacity || f->sent_count >= HAL_FAKE_LOG_MAX) {
        f->sent_rejected++;
        return HAL_ERR_FULL;
    }
    hal_fake_frame_t *slot = &f->sent[f->sent_count++];
    slot->channel = channel;
    slot->len = len;
    memcpy(slot->bytes, frame, len);
    return HAL_OK;
}

static size_t fake_radio_receive(void *ctx, hal_radio_channel_t channel, uint8_t *buf, size_t cap)
{
    hal_fake_t *f = as_fake(ctx);
    if (channel >= HAL_RADIO_CHANNEL_COUNT || f->rx_count[channel] == 0u) {
        return 0u;
    }
    const hal_fake_frame_t *slot = &f->rx[channel][f->rx_head[channel]];
    f->rx_head[channel] = (f->rx_head[channel] + 1u) % HAL_FAKE_RX_MAX;
    f->rx_count[channel]--;
    if (slot->len > cap || buf == NULL) {
        f->rx_dropped[channel]++; /* hal.h: never truncated */
        return 0u;
    }
    memcpy(buf, slot->bytes, slot->len);
    return slot->len;
}

static hal_position_t fake_gps_read(void *ctx) { return as_fake(ctx)->position; }
static float fake_compass_read(void *ctx) { return as_fake(ctx)->heading_rad; }
static uint32_t fake_clock_ms(void *ctx) { return as_fake(ctx)->now_ms; }

static uint32_t fake_random_u32(void *ctx)
{
    hal_fake_t *f = as_fake(ctx);
    f->random_calls++;
    if (f->random_script_pos < f->random_script_len) {
        return f->random_script[f->random_script_pos++];
    }
    uint32_t x = f->random_seed; /* xorshift32 (Marsaglia 2003) */
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    f->random_seed = x;
    return x;
}

static void fake_telemetry(void *ctx, uint8_t type_id, const uint8_t *payload, size_t len)
{
    hal_fake_t *f = as_fake(ctx);
    if (f->telemetry_count >= HAL_FAKE_LOG_MAX || len > HAL_RADIO_FRAME_MAX) {
        f->telemetry_dropped++;
        return;
    }
    hal_fake_telemetry_t *slot = &f->telemetry[f->telemetry_count++];
    slot->type_id = type_id;
    slot->len = len;
    memcpy(slot->bytes, payload, len);
}

static int32_t fake_host_choice(void *ctx) { return as_fake(ctx)->host_choice; }

static size_t fake_model_receive(void *ctx, uint8_t *buf, size_t cap)
{
    hal_fake_t *f = as_fake(ctx);
    if (f->model_count == 0u) {
        return 0u;
    }
    const hal_fake_frame_t *slot = &f->model_rx[f->model_head];
    f->model_head = (f->model_head + 1u) % HAL_FAKE_MODEL_MAX;
    f->model_count--;
    if (slot->len > cap || buf == NULL) {
        f->model_dropped++; /* hal.h: never truncated */
        return 0u;
    }
    memcpy(buf, slot->bytes, slot->len);
    return slot->len;
}

static bool fake_radio_key(void *ctx, uint8_t key[HAL_RADIO_KEY_SIZE])
{
    const hal_fake_t *f = as_fake(ctx);
    if (!f->radio_key_set) {
        return false;
    }
    memcpy(key, f->radio_key, HAL_RADIO_KEY_SIZE);
    return true;
}

static const hal_ops_t fake_ops = {
    .robot_id = fake_robot_id,
    .motor_set = fake_motor_set,
    .ir_read = fake_ir_read,
    .gap_read = fake_gap_read,
    .dirt_read = fake_dirt_read,
    .gripper_connect = fake_gripper_connect,
    .gripper_disconnect = fake_gripper_disconnect,
    .gripper_state = fake_gripper_state,
    .gripper_camera = fake_gripper_camera,
    .led_set = fake_led_set,
    .radio_send = fake_radio_send,
    .radio_receive = fake_radio_receive,
    .gps_read = fake_gps_read,
    .compass_read = fake_compass_read,
    .clock_ms = fake_clock_ms,
    .random_u32 = fake_random_u32,
    .telemetry = fake_telemetry,
    .host_choice = fake_host_choice,
    .model_receive = fake_model_receive,
    .radio_key = fake_radio_key,
};

void hal_fake_init(hal_fake_t *fake)
{
    memset(fake, 0, sizeof *fake);
    fake->connect_result = HAL_OK;
    fake->camera = HAL_LED_OFF;
    fake->led = HAL_LED_OFF;
    fake->gripper = HAL_GRIPPER_OPEN;
    fake->random_seed = 1u;
    fake->radio_tx_capacity = HAL_FAKE_LOG_MAX;
    fake->host_choice = HAL_HOST_CHOICE_NONE;
    fake->hal.ops = &fake_ops;
    fake->hal.ctx = fake;
}

bool hal_fake_push_rx(hal_fake_t *fake, hal_radio_channel_t channel,
                      const uint8_t *bytes, size_t len)
{
    if (channel >= HAL_RADIO_CHANNEL_COUNT || len == 0u || len > HAL_RADIO_FRAME_MAX ||
        fake->rx_count[channel] >= HAL_FAKE_RX_MAX) {
        return false;
    }
    const unsigned tail = (fake->rx_head[channel] + fake->rx_count[channel]) % HAL_FAKE_RX_MAX;
    hal_fake_frame_t *slot = &fake->rx[channel][tail];
    slot->channel = channel;
    slot->len = len;
    memcpy(slot->bytes, bytes, len);
    fake->rx_count[channel]++;
    return true;
}

bool hal_fake_script_random(hal_fake_t *fake, const uint32_t *words, unsigned count)
{
    if (count > HAL_FAKE_RANDOM_MAX) {
        return false;
    }
    memcpy(fake->random_script, words, count * sizeof words[0]);
    fake->random_script_len = count;
    fake->random_script_pos = 0u;
    return true;
}

const hal_fake_motor_cmd_t *hal_fake_last_motor(const hal_fake_t *fake)
{
    return fake->motor_count == 0u ? NULL : &fake->motor[fake->motor_count - 1u];
}

bool hal_fake_push_model(hal_fake_t *fake, const uint8_t *bytes, size_t len)
{
    if (fake->model_count >= HAL_FAKE_MODEL_MAX || len == 0u || len > HAL_MODEL_MESSAGE_MAX || bytes == NULL) {
        return false;
    }
    hal_fake_frame_t *slot = &fake->model_rx[(fake->model_head + fake->model_count) % HAL_FAKE_MODEL_MAX];
    slot->channel = HAL_RADIO_HH; /* not a radio channel: unused */
    slot->len = len;
    memcpy(slot->bytes, bytes, len);
    fake->model_count++;
    return true;
}
