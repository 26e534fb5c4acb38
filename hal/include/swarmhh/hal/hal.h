/* The hardware abstraction contract: every sensor, actuator, clock, random
 * source and radio a robot's firmware may touch, and nothing else.
 *
 * A HAL is a table of function pointers (hal_ops_t) plus an opaque context
 * (Zephyr-driver style). The firmware holds a `const hal_t *` inside its
 * per-robot context, so N robots in one process are N contexts bound to N
 * HAL instances; callers never know which implementation they hold
 * (hal/sim, hal/board/<target>, hal/fake).
 *
 * Frame of reference (all implementations agree on it):
 *   - The world is the facade plane seen from the front, right-handed:
 *     +x to the right, +y up the facade. (The thesis's Webots frame uses the
 *     x-z plane; its z corresponds to our y.)
 *   - Headings and bearings are radians, counter-clockwise positive, with
 *     0 along +x for world headings and 0 straight ahead for body bearings.
 *   - Lengths are metres, times milliseconds, speeds SI.
 *
 * Every call documents its units and ranges. Calls never block.
 */
#ifndef SWARMHH_HAL_HAL_H
#define SWARMHH_HAL_HAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "swarmhh/hal/robot_facts.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Fixed hardware facts ---------------------------------------------- */

/* The robot's geometry and limits (HAL_IR_COUNT, HAL_IR_RANGE_M,
 * HAL_IR_SPACING_RAD, HAL_V_MAX_MPS, ...) are in robot_facts.h, once. */

#define HAL_RADIO_FRAME_MAX 128u    /* bytes in one radio frame, all headers included */
#define HAL_HOST_CHOICE_NONE (-1)   /* host_choice: nothing chosen */
#define HAL_MODEL_MESSAGE_MAX 128u  /* bytes in one model-channel message (a model chunk's payload) */
#define HAL_RADIO_KEY_SIZE 16u      /* bytes in the swarm's radio key (radio_key) */

/* Result of HAL calls that can fail. */
typedef enum hal_status {
    HAL_OK = 0,
    HAL_ERR_INVALID,    /* argument out of its documented range */
    HAL_ERR_FULL,       /* a bounded queue is full; the item was dropped and counted */
    HAL_ERR_NOT_ALIGNED,/* gripper: no neighbour aligned within tolerance */
    HAL_ERR_BUSY,       /* gripper: already connected */
    HAL_STATUS_COUNT
} hal_status_t;

/* Dirt cameras, in the order of Fig. 3.5 (front, left, back, right). */
typedef enum hal_dirt_camera {
    HAL_DIRT_FRONT = 0,
    HAL_DIRT_LEFT,
    HAL_DIRT_BACK,
    HAL_DIRT_RIGHT,
    HAL_DIRT_COUNT
} hal_dirt_camera_t;

/* Gap sensors underneath the body (Fig. 3.5: g_f and g_b). */
typedef enum hal_gap_sensor {
    HAL_GAP_FRONT = 0,
    HAL_GAP_BACK,
    HAL_GAP_COUNT
} hal_gap_sensor_t;

/* Body LED colours. Behaviours use them as a handshake (§4.3.1: green means
 * "docked, connect to me"). */
typedef enum hal_led {
    HAL_LED_OFF = 0,
    HAL_LED_RED,
    HAL_LED_GREEN,
    HAL_LED_BLUE,
    HAL_LED_YELLOW,
    HAL_LED_WHITE,
    HAL_LED_COUNT
} hal_led_t;

/* Gripper state. */
typedef enum hal_gripper_state {
    HAL_GRIPPER_OPEN = 0,     /* holding nothing */
    HAL_GRIPPER_CONNECTED,    /* rigidly joined to the neighbour in front */
    HAL_GRIPPER_STATE_COUNT
} hal_gripper_state_t;

/* The two logical radio channels (§3.2.3): the hyper-heuristic layer and the
 * robot-control layer never share one. */
typedef enum hal_radio_channel {
    HAL_RADIO_HH = 0,
    HAL_RADIO_CONTROL,
    HAL_RADIO_CHANNEL_COUNT
} hal_radio_channel_t;

/* Planar position from GPS [m], world frame. */
typedef struct hal_position {
    float x_m;
    float y_m;
} hal_position_t;

/* The implementation's function table. Every pointer must be set; `ctx` is
 * the implementation's own state, passed back unchanged. */
typedef struct hal_ops {
    /* Identity: this robot's id, unique in its swarm, 0..65534 (65535 is the
     * broadcast address of the radio layer). */
    uint16_t (*robot_id)(void *ctx);

    /* Motors: commanded wheel angular speeds [rad/s], positive drives the
     * wheel forward. Values are clamped by the implementation to the motor
     * limit HAL_WHEEL_MAX_RADPS = V_max / R (Table 3.1: 0.5 / 0.167 ≈ 2.99
     * rad/s). Held until the next call. */
    void (*motor_set)(void *ctx, float left_radps, float right_radps);

    /* IR proximity, all 12 at once: proximity[i] in [0, 1], where 0 means
     * nothing within HAL_IR_RANGE_M and 1 means touching. Linear in
     * distance: d = (1 - proximity) * HAL_IR_RANGE_M, measured from the body
     * surface along bearing i * HAL_IR_SPACING_RAD. */
    void (*ir_read)(void *ctx, float proximity[HAL_IR_COUNT]);

    /* Gap sensor: true while the sensor sees no surface beneath it. */
    bool (*gap_read)(void *ctx, hal_gap_sensor_t which);

    /* Dirt cameras: fraction in [0, 1] of dirty surface in each cone (the
     * share of "dirty pixels" D_t of Eq. 3.4); 0 over a gap. */
    void (*dirt_read)(void *ctx, float dirt[HAL_DIRT_COUNT]);

    /* Gripper. connect: join rigidly to a neighbour aligned in front
     * (HAL_OK, HAL_ERR_NOT_ALIGNED, HAL_ERR_BUSY). disconnect: release;
     * harmless when open. */
    hal_status_t (*gripper_connect)(void *ctx);
    void (*gripper_disconnect)(void *ctx);
    hal_gripper_state_t (*gripper_state)(void *ctx);
    /* Gripper camera: LED colour of the robot aligned in front of the
     * gripper, HAL_LED_OFF when none is aligned. */
    hal_led_t (*gripper_camera)(void *ctx);

    /* Body LED colour, held until the next call. */
    void (*led_set)(void *ctx, hal_led_t colour);

    /* Radio. send: queue one frame of 1..HAL_RADIO_FRAME_MAX bytes for
     * broadcast on `channel` (HAL_OK, HAL_ERR_INVALID, HAL_ERR_FULL).
     * receive: pop the oldest frame received on `channel` into buf
     * (capacity cap bytes); returns its length, 0 if none is waiting. A
     * frame longer than cap is dropped and counted, never truncated. */
    hal_status_t (*radio_send)(void *ctx, hal_radio_channel_t channel,
                               const uint8_t *frame, size_t len);
    size_t (*radio_receive)(void *ctx, hal_radio_channel_t channel,
                            uint8_t *buf, size_t cap);

    /* Localisation: GPS position [m] and compass heading [rad] in (-pi, pi],
     * CCW from +x. */
    hal_position_t (*gps_read)(void *ctx);
    float (*compass_read)(void *ctx);

    /* Monotonic clock [ms] since power-on. Wraps after 2^32 ms (49.7 days);
     * callers compare times by unsigned subtraction. */
    uint32_t (*clock_ms)(void *ctx);

    /* Random source: uniformly distributed 32-bit words. The only source of
     * randomness the firmware has (DESIGN.md invariant 4). */
    uint32_t (*random_u32)(void *ctx);

    /* Telemetry: one LCM-encoded message of a proto/telemetry type, for the
     * host's logs and pictures (DESIGN.md invariant 8). `type_id` is the
     * proto_type_t of the payload. Best effort: may be dropped. */
    void (*telemetry)(void *ctx, uint8_t type_id, const uint8_t *payload,
                      size_t len);

    /* Host choice: what an agent outside the robot (a learner on the host
     * driving a simulated swarm, an operator's console) has chosen for this
     * robot to run, as an index into the choices of the controller that
     * reads it (controller/host.h: its heuristic set, or the action bins),
     * or HAL_HOST_CHOICE_NONE while nothing is chosen. Held until the agent
     * changes it. Only the `host` controller reads it; a platform with no
     * such agent returns HAL_HOST_CHOICE_NONE. */
    int32_t (*host_choice)(void *ctx);

    /* Model channel, host to robot (a trainer's model blobs, DESIGN.md's
     * "model blobs" input): pop the oldest message delivered to this robot,
     * one LCM-encoded proto model_chunk_t payload of at most
     * HAL_MODEL_MESSAGE_MAX bytes, into buf (capacity cap); returns its
     * length, 0 if none is waiting. A message longer than cap is dropped
     * and counted, never truncated. A platform with no host link returns 0. */
    size_t (*model_receive)(void *ctx, uint8_t *buf, size_t cap);

    /* Radio key: the swarm's secret for authenticated frames (the frame
     * format v2's SipHash-2-4 MAC, proto/frame/include/swarmhh/proto/frame.h;
     * docs/security.md), HAL_RADIO_KEY_SIZE bytes, any value, written to
     * key[0 .. HAL_RADIO_KEY_SIZE-1]. Returns false, key untouched, when the
     * swarm runs without authentication (v1 frames). The firmware reads it
     * once, at robot_init: it is constant for a run, and every robot of a
     * swarm holds the same one. The board's comes from its configuration,
     * the simulator's from the scenario (radio_key) or --radio-key. */
    bool (*radio_key)(void *ctx, uint8_t key[HAL_RADIO_KEY_SIZE]);
} hal_ops_t;

/* A bound HAL instance. */
typedef struct hal {
    const hal_ops_t *ops;
    void *ctx;
} hal_t;

/* ---- Call wrappers: what firmware code writes ---------------------------- */

static inline uint16_t hal_robot_id(const hal_t *h) { return h->ops->robot_id(h->ctx); }
static inline void hal_motor_set(const hal_t *h, float left_radps, float right_radps)
{
    h->ops->motor_set(h->ctx, left_radps, right_radps);
}
static inline void hal_ir_read(const hal_t *h, float proximity[HAL_IR_COUNT])
{
    h->ops->ir_read(h->ctx, proximity);
}
static inline bool hal_gap_read(const hal_t *h, hal_gap_sensor_t which)
{
    return h->ops->gap_read(h->ctx, which);
}
static inline void hal_dirt_read(const hal_t *h, float dirt[HAL_DIRT_COUNT])
{
    h->ops->dirt_read(h->ctx, dirt);
}
static inline hal_status_t hal_gripper_connect(const hal_t *h) { return h->ops->gripper_connect(h->ctx); }
static inline void hal_gripper_disconnect(const hal_t *h) { h->ops->gripper_disconnect(h->ctx); }
static inline hal_gripper_state_t hal_gripper_state(const hal_t *h) { return h->ops->gripper_state(h->ctx); }
static inline hal_led_t hal_gripper_camera(const hal_t *h) { return h->ops->gripper_camera(h->ctx); }
static inline void hal_led_set(const hal_t *h, hal_led_t colour) { h->ops->led_set(h->ctx, colour); }
static inline hal_status_t hal_radio_send(const hal_t *h, hal_radio_channel_t channel,
                                          const uint8_t *frame, size_t len)
{
    return h->ops->radio_send(h->ctx, channel, frame, len);
}
static inline size_t hal_radio_receive(const hal_t *h, hal_radio_channel_t channel,
                                       uint8_t *buf, size_t cap)
{
    return h->ops->radio_receive(h->ctx, channel, buf, cap);
}
static inline hal_position_t hal_gps_read(const hal_t *h) { return h->ops->gps_read(h->ctx); }
static inline float hal_compass_read(const hal_t *h) { return h->ops->compass_read(h->ctx); }
static inline uint32_t hal_clock_ms(const hal_t *h) { return h->ops->clock_ms(h->ctx); }
static inline uint32_t hal_random_u32(const hal_t *h) { return h->ops->random_u32(h->ctx); }
static inline void hal_telemetry(const hal_t *h, uint8_t type_id, const uint8_t *payload, size_t len)
{
    h->ops->telemetry(h->ctx, type_id, payload, len);
}
static inline int32_t hal_host_choice(const hal_t *h) { return h->ops->host_choice(h->ctx); }

static inline size_t hal_model_receive(const hal_t *h, uint8_t *buf, size_t cap)
{
    return h->ops->model_receive(h->ctx, buf, cap);
}

static inline bool hal_radio_key(const hal_t *h, uint8_t key[HAL_RADIO_KEY_SIZE])
{
    return h->ops->radio_key(h->ctx, key);
}

/* Bearing [rad] of IR sensor i, CCW from straight ahead. */
static inline float hal_ir_bearing_rad(unsigned i) { return (float)i * HAL_IR_SPACING_RAD; }

#ifdef __cplusplus
}
#endif

#endif /* SWARMHH_HAL_HAL_H */
