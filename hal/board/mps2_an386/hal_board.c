/* Every hal_ops_t entry for the mps2-an386 QEMU board (see hal_board.h). */
#include "hal_board.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "console.h"
#include "fmt.h"

#define BOARD_PI_F 3.14159265f
#define BOARD_TWO_PI_F 6.28318531f
#define BOARD_MS_PER_S 1000.0f
#define BOARD_MILLI 1000.0f             /* console prints SI values ×1000 */
#define BOARD_ECHO_BYTES 4u             /* leading frame bytes shown in an echo */

static const char *const board_led_names[HAL_LED_COUNT] = {
    [HAL_LED_OFF] = "OFF",       [HAL_LED_RED] = "RED",   [HAL_LED_GREEN] = "GREEN",
    [HAL_LED_BLUE] = "BLUE",     [HAL_LED_YELLOW] = "YELLOW", [HAL_LED_WHITE] = "WHITE",
};
static const char *const board_channel_names[HAL_RADIO_CHANNEL_COUNT] = {
    [HAL_RADIO_HH] = "hh",
    [HAL_RADIO_CONTROL] = "control",
};

hal_board_config_t hal_board_default_config(void)
{
    hal_board_config_t cfg = {
        .robot_id = 1u,
        .random_seed = 0x5EED1234u,
        .body_radius_m = HAL_BODY_RADIUS_M,       /* Table 3.1 */
        .wheel_base_m = HAL_WHEEL_BASE_M,         /* Table 3.1: L */
        .wheel_radius_m = HAL_WHEEL_RADIUS_M,     /* Table 3.1: R */
        .wheel_limit_radps = HAL_WHEEL_MAX_RADPS, /* Table 3.1: V_max / R */
        .start_position = { .x_m = 0.0f, .y_m = 0.0f },
        .start_heading_rad = 0.0f,
        /* 1.3 m away at ~16° to the left: its surface is 0.33 m from the
         * body's, inside R_avoid (Table 4.2: 0.46 m) and IR range. */
        .obstacle = { .centre = { .x_m = 1.25f, .y_m = 0.35f }, .radius_m = 0.67f },
        .dirt = {
            [HAL_DIRT_FRONT] = 0.40f,
            [HAL_DIRT_LEFT] = 0.25f,
            [HAL_DIRT_BACK] = 0.05f,
            [HAL_DIRT_RIGHT] = 0.30f,
        },
#ifdef SWARMHH_BOARD_RADIO_KEY_BYTES
        .radio_key_set = true,
        .radio_key = { SWARMHH_BOARD_RADIO_KEY_BYTES },
#else
        .radio_key_set = false,
#endif
        .echo_limit = 8u,
        .echo_wheels = true,
    };
    return cfg;
}

static hal_board_t *board_of(void *ctx) { return (hal_board_t *)ctx; }

static float board_wrap_rad(float a)
{
    while (a > BOARD_PI_F) {
        a -= BOARD_TWO_PI_F;
    }
    while (a <= -BOARD_PI_F) {
        a += BOARD_TWO_PI_F;
    }
    return a;
}

static void board_fmt_tick(fmt_line_t *line, const hal_board_t *b)
{
    fmt_str(line, "tick ");
    fmt_u32(line, b->tick);
    fmt_char(line, ' ');
}

/* ---- hal_ops_t entries ---------------------------------------------------- */

static uint16_t board_robot_id(void *ctx) { return board_of(ctx)->cfg.robot_id; }

static float board_clamp_wheel(hal_board_t *b, float radps)
{
    const float limit = b->cfg.wheel_limit_radps;
    if (radps > limit) {
        b->motor_clamped++;
        return limit;
    }
    if (radps < -limit) {
        b->motor_clamped++;
        return -limit;
    }
    return radps;
}

static void board_motor_set(void *ctx, float left_radps, float right_radps)
{
    hal_board_t *b = board_of(ctx);
    b->motor_calls++;

    const char *note = "";
    if (!isfinite(left_radps) || !isfinite(right_radps)) {
        /* A motor driver given garbage stops rather than runs away. */
        b->motor_nonfinite++;
        b->left_radps = 0.0f;
        b->right_radps = 0.0f;
        note = " NON-FINITE: wheels stopped";
    } else {
        const uint32_t clamped_before = b->motor_clamped;
        b->left_radps = board_clamp_wheel(b, left_radps);
        b->right_radps = board_clamp_wheel(b, right_radps);
        if (b->motor_clamped != clamped_before) {
            note = " (clamped)";
        }
    }
    if (!b->cfg.echo_wheels) {
        return;
    }
    fmt_line_t line;
    fmt_init(&line);
    board_fmt_tick(&line, b);
    fmt_str(&line, "wheels L=");
    fmt_scaled(&line, left_radps, BOARD_MILLI);
    fmt_str(&line, " R=");
    fmt_scaled(&line, right_radps, BOARD_MILLI);
    fmt_str(&line, " mrad/s");
    fmt_str(&line, note);
    console_line(&line);
}

/* hal.h: proximity = 1 - d / range, d measured from the body surface along
 * the sensor's bearing to the first point of the obstacle on that ray. */
static float board_ir_one(const hal_board_t *b, float ray_rad)
{
    const float cx = b->cfg.obstacle.centre.x_m - b->position.x_m;
    const float cy = b->cfg.obstacle.centre.y_m - b->position.y_m;
    const float ux = cosf(ray_rad);
    const float uy = sinf(ray_rad);
    const float along = cx * ux + cy * uy;        /* centre projected on the ray */
    const float perp_sq = cx * cx + cy * cy - along * along;
    const float r = b->cfg.obstacle.radius_m;
    if (perp_sq > r * r) {
        return 0.0f; /* the ray passes the cylinder */
    }
    const float half_chord = sqrtf(r * r - perp_sq);
    if (along + half_chord <= 0.0f) {
        return 0.0f; /* the cylinder is behind this sensor */
    }
    const float d_m = (along - half_chord) - b->cfg.body_radius_m;
    if (d_m <= 0.0f) {
        return 1.0f; /* touching (or overlapping) */
    }
    if (d_m >= HAL_IR_RANGE_M) {
        return 0.0f;
    }
    return 1.0f - d_m / HAL_IR_RANGE_M;
}

static void board_ir_read(void *ctx, float proximity[HAL_IR_COUNT])
{
    const hal_board_t *b = board_of(ctx);
    for (unsigned i = 0u; i < HAL_IR_COUNT; ++i) {
        proximity[i] = board_ir_one(b, b->heading_rad + hal_ir_bearing_rad(i));
    }
}

static bool board_gap_read(void *ctx, hal_gap_sensor_t which)
{
    (void)ctx;
    (void)which;
    return false; /* this world has no gaps */
}

static void board_dirt_read(void *ctx, float dirt[HAL_DIRT_COUNT])
{
    const hal_board_t *b = board_of(ctx);
    for (unsigned i = 0u; i < HAL_DIRT_COUNT; ++i) {
        dirt[i] = b->cfg.dirt[i];
    }
}

static hal_status_t board_gripper_connect(void *ctx)
{
    board_of(ctx)->gripper_attempts++;
    return HAL_ERR_NOT_ALIGNED; /* no neighbour to connect to */
}

static void board_gripper_disconnect(void *ctx) { (void)ctx; }

static hal_gripper_state_t board_gripper_state(void *ctx)
{
    (void)ctx;
    return HAL_GRIPPER_OPEN;
}

static hal_led_t board_gripper_camera(void *ctx)
{
    (void)ctx;
    return HAL_LED_OFF; /* nobody aligned in front */
}

static void board_led_set(void *ctx, hal_led_t colour)
{
    hal_board_t *b = board_of(ctx);
    if (colour == b->led) {
        return;
    }
    fmt_line_t line;
    fmt_init(&line);
    board_fmt_tick(&line, b);
    fmt_str(&line, "led ");
    if ((unsigned)colour < HAL_LED_COUNT) {
        b->led = colour;
        fmt_str(&line, board_led_names[colour]);
    } else {
        fmt_str(&line, "INVALID ");
        fmt_u32(&line, (uint32_t)colour);
    }
    console_line(&line);
}

static void board_fmt_bytes(fmt_line_t *line, const uint8_t *bytes, size_t len)
{
    static const char hex[] = "0123456789abcdef";
    for (size_t i = 0u; i < len && i < BOARD_ECHO_BYTES; ++i) {
        fmt_char(line, hex[bytes[i] >> 4]);
        fmt_char(line, hex[bytes[i] & 0xFu]);
    }
    if (len > BOARD_ECHO_BYTES) {
        fmt_str(line, "..");
    }
}

static hal_status_t board_radio_send(void *ctx, hal_radio_channel_t channel,
                                     const uint8_t *frame, size_t len)
{
    hal_board_t *b = board_of(ctx);
    if ((unsigned)channel >= HAL_RADIO_CHANNEL_COUNT || frame == NULL || len == 0u ||
        len > HAL_RADIO_FRAME_MAX) {
        b->radio_rejected++;
        return HAL_ERR_INVALID;
    }
    const uint32_t n = ++b->radio_frames[channel];
    b->radio_bytes += (uint32_t)len;
    if (n <= b->cfg.echo_limit) {
        fmt_line_t line;
        fmt_init(&line);
        board_fmt_tick(&line, b);
        fmt_str(&line, "radio ch=");
        fmt_str(&line, board_channel_names[channel]);
        fmt_str(&line, " #");
        fmt_u32(&line, n);
        fmt_str(&line, " len=");
        fmt_u32(&line, (uint32_t)len);
        fmt_str(&line, " data=");
        board_fmt_bytes(&line, frame, len);
        console_line(&line);
    }
    return HAL_OK;
}

static size_t board_radio_receive(void *ctx, hal_radio_channel_t channel, uint8_t *buf,
                                  size_t cap)
{
    hal_board_t *b = board_of(ctx);
    if ((unsigned)channel >= HAL_RADIO_CHANNEL_COUNT || (buf == NULL && cap > 0u)) {
        b->radio_rejected++;
    }
    return 0u; /* alone: no other robot in range, and a radio hears not its own broadcast */
}

static hal_position_t board_gps_read(void *ctx) { return board_of(ctx)->position; }

static float board_compass_read(void *ctx) { return board_of(ctx)->heading_rad; }

static uint32_t board_clock_ms(void *ctx) { return board_of(ctx)->now_ms; }

static uint32_t board_random_u32(void *ctx)
{
    /* xorshift32 (Marsaglia 2003, shifts 13, 17, 5): never yields 0 from a
     * non-zero state. */
    hal_board_t *b = board_of(ctx);
    uint32_t x = b->random_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    b->random_state = x;
    return x;
}

static void board_telemetry(void *ctx, uint8_t type_id, const uint8_t *payload, size_t len)
{
    hal_board_t *b = board_of(ctx);
    const uint32_t n = ++b->telemetry_messages;
    b->telemetry_bytes += (uint32_t)len;
    if (n <= b->cfg.echo_limit) {
        fmt_line_t line;
        fmt_init(&line);
        board_fmt_tick(&line, b);
        fmt_str(&line, "telemetry #");
        fmt_u32(&line, n);
        fmt_str(&line, " type=");
        fmt_u32(&line, type_id);
        fmt_str(&line, " len=");
        fmt_u32(&line, (uint32_t)len);
        if (payload != NULL) {
            fmt_str(&line, " data=");
            board_fmt_bytes(&line, payload, len);
        }
        console_line(&line);
    }
}

/* No host agent on the board: nothing is ever chosen for it. */
static int32_t board_host_choice(void *ctx)
{
    (void)ctx;
    return HAL_HOST_CHOICE_NONE;
}

/* The board has no host link for model blobs: its model is compiled in. */
static size_t board_model_receive(void *ctx, uint8_t *buf, size_t cap)
{
    (void)ctx;
    (void)buf;
    (void)cap;
    return 0u;
}

static bool board_radio_key(void *ctx, uint8_t key[HAL_RADIO_KEY_SIZE])
{
    const hal_board_t *b = board_of(ctx);
    if (!b->cfg.radio_key_set) {
        return false;
    }
    memcpy(key, b->cfg.radio_key, HAL_RADIO_KEY_SIZE);
    return true;
}

static const hal_ops_t board_ops = {
    .robot_id = board_robot_id,
    .motor_set = board_motor_set,
    .ir_read = board_ir_read,
    .gap_read = board_gap_read,
    .dirt_read = board_dirt_read,
    .gripper_connect = board_gripper_connect,
    .gripper_disconnect = board_gripper_disconnect,
    .gripper_state = board_gripper_state,
    .gripper_camera = board_gripper_camera,
    .led_set = board_led_set,
    .radio_send = board_radio_send,
    .radio_receive = board_radio_receive,
    .gps_read = board_gps_read,
    .compass_read = board_compass_read,
    .clock_ms = board_clock_ms,
    .random_u32 = board_random_u32,
    .telemetry = board_telemetry,
    .host_choice = board_host_choice,
    .model_receive = board_model_receive,
    .radio_key = board_radio_key,
};

/* ---- Board control -------------------------------------------------------- */

void hal_board_init(hal_board_t *board, const hal_board_config_t *cfg)
{
    *board = (hal_board_t){
        .hal = { .ops = &board_ops, .ctx = board },
        .cfg = *cfg,
        .now_ms = 0u,
        .tick = 1u,
        .random_state = cfg->random_seed != 0u ? cfg->random_seed : 1u,
        .position = cfg->start_position,
        .heading_rad = board_wrap_rad(cfg->start_heading_rad),
        .led = HAL_LED_OFF,
    };
    board->min_clearance_m = hal_board_clearance_m(board);
}

float hal_board_clearance_m(const hal_board_t *board)
{
    const float dx = board->cfg.obstacle.centre.x_m - board->position.x_m;
    const float dy = board->cfg.obstacle.centre.y_m - board->position.y_m;
    return sqrtf(dx * dx + dy * dy) - board->cfg.obstacle.radius_m - board->cfg.body_radius_m;
}

void hal_board_advance(hal_board_t *board, uint32_t dt_ms)
{
    const float dt_s = (float)dt_ms / BOARD_MS_PER_S;
    const float r = board->cfg.wheel_radius_m;
    /* Eq. 3.1, 3.2 inverted: v = R (l + r) / 2, ω = R (r − l) / L. */
    const float v_mps = r * (board->left_radps + board->right_radps) * 0.5f;
    const float omega_radps = r * (board->right_radps - board->left_radps) / board->cfg.wheel_base_m;
    const float mid_heading = board->heading_rad + 0.5f * omega_radps * dt_s;
    board->position.x_m += v_mps * cosf(mid_heading) * dt_s;
    board->position.y_m += v_mps * sinf(mid_heading) * dt_s;
    board->heading_rad = board_wrap_rad(board->heading_rad + omega_radps * dt_s);

    board->now_ms += dt_ms;
    board->tick++;

    const float clearance = hal_board_clearance_m(board);
    if (clearance < board->min_clearance_m) {
        board->min_clearance_m = clearance;
    }
}
