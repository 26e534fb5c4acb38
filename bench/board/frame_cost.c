/* Instructions per radio frame on the mps2-an386 image under QEMU, counted
 * as tick_cost.c counts a control tick (bench_clock.h): encoding and
 * decoding the smallest (control) and largest (q_score) radio messages as
 * v1 frames (CRC only) and as v2 frames (SipHash-2-4 tag, then CRC;
 * docs/security.md), the receiver's replay window included; and
 * SipHash-2-4 alone over the bytes it covers. Not a test: it prints
 * figures (CONVENTIONS.md, benchmarks); it exits 1 only if a frame it made
 * does not decode, or the scale is not instruction counts. */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "bench_clock.h"
#include "console.h"
#include "fmt.h"
#include "startup.h"
#include "swarmhh/proto/frame.h"

#define BENCH_FRAME_RUNS 64u /* timed calls per figure; the mean is printed */

static const proto_frame_key_t bench_key = { .bytes = { 0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09,
                                                        0x0a, 0x0b, 0x0c, 0x0d, 0x0e, 0x0f } };

typedef struct frame_case {
    const char *name;
    proto_type_t type;
    proto_msg_t msg;
} frame_case_t;

static void print_figure(const char *what, const char *name, uint32_t instructions, size_t bytes)
{
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "  ");
    fmt_str(&line, what);
    fmt_str(&line, " ");
    fmt_str(&line, name);
    fmt_str(&line, ": ");
    fmt_u32(&line, instructions);
    fmt_str(&line, " instructions/frame, ");
    fmt_u32(&line, (uint32_t)bytes);
    fmt_str(&line, " B");
    console_line(&line);
}

/* Times one case; false if a frame does not decode. */
static bool run_case(const frame_case_t *c, uint32_t *sink)
{
    const proto_frame_header_t hdr = proto_frame_header_for(c->type, 7u, 0u);
    uint8_t v1[PROTO_FRAME_MAX], v2[PROTO_FRAME_MAX];
    size_t len1 = 0u, len2 = 0u;
    uint32_t t0 = bench_now();
    for (uint32_t i = 0; i < BENCH_FRAME_RUNS; i++) {
        (void)proto_frame_encode(&hdr, &c->msg, v1, sizeof v1, &len1);
    }
    const uint32_t enc1 = bench_instructions(t0, bench_now()) / BENCH_FRAME_RUNS;
    t0 = bench_now();
    for (uint32_t i = 0; i < BENCH_FRAME_RUNS; i++) {
        (void)proto_frame_encode_auth(&hdr, 0x00010000u + i, &bench_key, &c->msg, v2, sizeof v2, &len2);
    }
    const uint32_t enc2 = bench_instructions(t0, bench_now()) / BENCH_FRAME_RUNS;

    proto_frame_header_t got;
    proto_msg_t msg;
    bool ok = true;
    t0 = bench_now();
    for (uint32_t i = 0; i < BENCH_FRAME_RUNS; i++) {
        ok = ok && proto_frame_decode(v1, len1, &got, &msg) == PROTO_FRAME_OK;
    }
    const uint32_t dec1 = bench_instructions(t0, bench_now()) / BENCH_FRAME_RUNS;
    /* The receiver's whole path: open (infer, MAC, window check), then record. */
    proto_replay_t replay;
    proto_replay_init(&replay);
    proto_replay_accept(&replay, 7u, 0x0000FFF0u);
    uint32_t counter = 0u;
    t0 = bench_now();
    for (uint32_t i = 0; i < BENCH_FRAME_RUNS; i++) {
        ok = ok && proto_frame_open(v2, len2, &bench_key, &replay, &got, &msg, &counter) == PROTO_FRAME_OK;
    }
    const uint32_t dec2 = bench_instructions(t0, bench_now()) / BENCH_FRAME_RUNS;
    const size_t mac_bytes = len2 - PROTO_FRAME_TAG_SIZE - PROTO_FRAME_CRC_SIZE + 2u; /* + the counter's high half */
    t0 = bench_now();
    uint64_t h = 0u;
    for (uint32_t i = 0; i < BENCH_FRAME_RUNS; i++) {
        h ^= proto_siphash24(bench_key.bytes, v2, mac_bytes);
    }
    const uint32_t mac = bench_instructions(t0, bench_now()) / BENCH_FRAME_RUNS;
    *sink ^= (uint32_t)h ^ counter;

    print_figure("encode v1", c->name, enc1, len1);
    print_figure("encode v2", c->name, enc2, len2);
    print_figure("decode v1", c->name, dec1, len1);
    print_figure("open v2  ", c->name, dec2, len2);
    print_figure("siphash  ", c->name, mac, mac_bytes);
    return ok && counter == 0x00010000u + BENCH_FRAME_RUNS - 1u;
}

int main(void)
{
    bench_systick_start();
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "swarmhh frame cost: mps2-an386, instructions per frame (SysTick x");
    fmt_u32(&line, BENCH_INSTRUCTIONS_PER_COUNT);
    fmt_str(&line, ", QEMU -icount shift=0), mean of ");
    fmt_u32(&line, BENCH_FRAME_RUNS);
    console_line(&line);
    uint32_t measured = 0u;
    const bool scale_ok = bench_calibrate(&measured);
    fmt_init(&line);
    fmt_str(&line, "calibration: a ");
    fmt_u32(&line, 2u * BENCH_CALIBRATION_LOOPS);
    fmt_str(&line, "-instruction loop measured ");
    fmt_u32(&line, measured);
    fmt_str(&line, scale_ok ? " (OK: instruction counts)" : " (NOT instruction counts: run with -icount shift=0)");
    console_line(&line);

    frame_case_t cases[2];
    memset(cases, 0, sizeof cases);
    cases[0].name = "control (smallest)";
    cases[0].type = PROTO_TYPE_CONTROL;
    cases[0].msg.control = (swarmhh_radio_control_t){ .sender_id = 7, .start = 1, .control_state = 1, .direction = 0,
                                                       .recipient = SWARMHH_RADIO_CONTROL_T_RECIPIENT_BROADCAST };
    cases[1].name = "q_score (largest)";
    cases[1].type = PROTO_TYPE_Q_SCORE;
    cases[1].msg.q_score.sender_id = 7;
    cases[1].msg.q_score.state = 100;
    cases[1].msg.q_score.count = SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX;
    for (int i = 0; i < SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX; i++) {
        cases[1].msg.q_score.q_scores[i] = 0.5f * (float)i;
    }
    bool ok = scale_ok;
    uint32_t sink = 0u;
    for (unsigned i = 0; i < 2u; i++) {
        ok = run_case(&cases[i], &sink) && ok;
    }
    __asm__ volatile("" : : "r"(sink));
    console_str(ok ? "frame cost: done" : "frame cost: a frame did not decode");
    return ok ? BOARD_EXIT_OK : BOARD_EXIT_CHECK_FAILED;
}
