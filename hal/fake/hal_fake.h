/* A scriptable HAL for unit tests: tests set the sensor values and the
 * clock, push inbound radio frames, and read back every actuator command,
 * LED change, sent frame and telemetry message the firmware produced.
 * Bounded logs: when one is full further entries are counted in
 * `*_dropped` and not stored. */
#ifndef SWARMHH_HAL_FAKE_HAL_FAKE_H
#define SWARMHH_HAL_FAKE_HAL_FAKE_H

#include "swarmhh/hal/hal.h"

#define HAL_FAKE_LOG_MAX 256u     /* entries kept per log */
#define HAL_FAKE_RX_MAX 32u       /* inbound frames queued per channel */
#define HAL_FAKE_RANDOM_MAX 64u   /* scripted random words */
#define HAL_FAKE_MODEL_MAX 256u   /* inbound model-channel messages queued (a 22 KB blob in 88-byte chunks) */

typedef struct hal_fake_motor_cmd {
    uint32_t time_ms;
    float left_radps;
    float right_radps;
} hal_fake_motor_cmd_t;

typedef struct hal_fake_frame {
    hal_radio_channel_t channel;
    size_t len;
    uint8_t bytes[HAL_RADIO_FRAME_MAX];
} hal_fake_frame_t;

typedef struct hal_fake_telemetry {
    uint8_t type_id;
    size_t len;
    uint8_t bytes[HAL_RADIO_FRAME_MAX];
} hal_fake_telemetry_t;

typedef struct hal_fake {
    /* ---- scripted inputs (tests write these) ---- */
    uint16_t robot_id;
    float ir[HAL_IR_COUNT];
    bool gap[HAL_GAP_COUNT];
    float dirt[HAL_DIRT_COUNT];
    hal_position_t position;
    float heading_rad;
    uint32_t now_ms;
    hal_status_t connect_result;     /* what gripper_connect returns next */
    hal_led_t camera;                /* what the gripper camera sees */
    /* Random words: the scripted ones are returned in order, then an
     * xorshift32 stream seeded by `random_seed` takes over. */
    uint32_t random_script[HAL_FAKE_RANDOM_MAX];
    unsigned random_script_len;
    unsigned random_script_pos;
    uint32_t random_seed;
    size_t radio_tx_capacity;        /* sends beyond this return HAL_ERR_FULL */
    int32_t host_choice;             /* what host_choice returns (init: HAL_HOST_CHOICE_NONE) */
    bool radio_key_set;              /* radio_key returns radio_key (init: false, v1 frames) */
    uint8_t radio_key[HAL_RADIO_KEY_SIZE];

    /* ---- recorded outputs (tests read these) ---- */
    hal_fake_motor_cmd_t motor[HAL_FAKE_LOG_MAX];
    unsigned motor_count;
    unsigned motor_dropped;
    hal_led_t led;
    hal_led_t led_history[HAL_FAKE_LOG_MAX];
    unsigned led_count;
    hal_gripper_state_t gripper;
    unsigned connect_calls;
    unsigned disconnect_calls;
    hal_fake_frame_t sent[HAL_FAKE_LOG_MAX];
    unsigned sent_count;
    unsigned sent_rejected;          /* sends refused (invalid or full) */
    hal_fake_telemetry_t telemetry[HAL_FAKE_LOG_MAX];
    unsigned telemetry_count;
    unsigned telemetry_dropped;
    unsigned random_calls;

    /* ---- inbound radio queues ---- */
    hal_fake_frame_t rx[HAL_RADIO_CHANNEL_COUNT][HAL_FAKE_RX_MAX];
    unsigned rx_head[HAL_RADIO_CHANNEL_COUNT];
    unsigned rx_count[HAL_RADIO_CHANNEL_COUNT];
    unsigned rx_dropped[HAL_RADIO_CHANNEL_COUNT]; /* popped but longer than the caller's buffer */

    /* ---- inbound model channel (hal_ops_t.model_receive) ---- */
    hal_fake_frame_t model_rx[HAL_FAKE_MODEL_MAX];
    unsigned model_head;
    unsigned model_count;
    unsigned model_dropped;          /* popped but longer than the caller's buffer */

    hal_t hal;                       /* bound to this fake by hal_fake_init */
} hal_fake_t;

/* Reset to quiet defaults (no obstacles, no gaps, clean surface, origin,
 * heading 0, time 0, gripper open, connect succeeds, random seed 1) and bind
 * `fake->hal`. */
void hal_fake_init(hal_fake_t *fake);

/* Queue a frame as if received on `channel`. Returns false when the queue
 * is full or len is 0 or above HAL_RADIO_FRAME_MAX. */
bool hal_fake_push_rx(hal_fake_t *fake, hal_radio_channel_t channel,
                      const uint8_t *bytes, size_t len);

/* Queue a model-channel message (a model chunk's payload). Returns false
 * when the queue is full or len is 0 or above HAL_MODEL_MESSAGE_MAX. */
bool hal_fake_push_model(hal_fake_t *fake, const uint8_t *bytes, size_t len);

/* Script the next random words. Returns false (and scripts nothing) when
 * count exceeds HAL_FAKE_RANDOM_MAX. */
bool hal_fake_script_random(hal_fake_t *fake, const uint32_t *words, unsigned count);

/* The last motor command, or NULL if none was issued. */
const hal_fake_motor_cmd_t *hal_fake_last_motor(const hal_fake_t *fake);

#endif /* SWARMHH_HAL_FAKE_HAL_FAKE_H */
