/* Instructions per inference of Fig. 6.1's int8 network (13-64-64-64-64-8,
 * per-channel requantisation) on the mps2-an386 image under QEMU, counted
 * as tick_cost.c counts a control tick (bench_clock.h), on three kernels
 * compiled with the same flags:
 *   dsp    nn_net_forward on nn_dense_s8, this build's path (SMLAD);
 *   c      the same network on nn_dense_s8_portable, the host's path;
 *   naive  a plain int8 loop over row-major weights (one multiply-add per
 *          weight, nn_requantize per output): the loop one writes first.
 * Not a test: it prints figures (CONVENTIONS.md, benchmarks). It does
 * check, and exits 1 if not, that the DSP path's outputs equal the naive
 * loop's bit for bit on all 8192 13-bit states, the plain-C path's on every
 * 32nd, and the plain-C path's on random networks of other shapes (odd
 * widths, rows outside a block of four, per-layer requantisation): the
 * board's half of "both paths give identical results". The kernel's code size is printed by the build target from
 * the image's symbols (nn_code_size.cmake). */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "bench_clock.h"
#include "console.h"
#include "fmt.h"
#include "nn_blob.h"
#include "nn_net.h"
#include "nn_test_blob.h"
#include "startup.h"

#define BENCH_NN_INPUTS 13u
#define BENCH_NN_OUTPUTS 8u
#define BENCH_NN_RUNS 64u            /* timed inferences per kernel, over as many states */
#define BENCH_NN_STATES 8192u        /* 2^13: every state of Table 5.1, for the equality check */
#define BENCH_NN_RANDOM_NETS 24u
#define BENCH_NN_BLOB_WORDS 4096u    /* 16 KiB: Fig. 6.1's 16 300 B blob */
#define BENCH_NN_INPUT_ONE 127       /* code of a set state bit (s_x = 1/127) */
#define BENCH_NN_STATE_STEP 127u     /* states timed: 0, 127, 254, ... (odd: every bit pattern mixes) */
#define BENCH_NN_LAYER_STEP 8u       /* the per-layer network's equality check: every 8th state */
#define BENCH_NN_C_STEP 32u          /* ... and the plain-C path's: every 32nd */

/* The image's one blob and the naive loop's row-major copy of it (board
 * code, one of each: DESIGN.md invariant 3 concerns the firmware). */
static uint32_t g_blob[BENCH_NN_BLOB_WORDS];
static int8_t g_naive_w[13u * 64u + 3u * 64u * 64u + 64u * 8u];

typedef void (*bench_kernel_t)(const nn_dense_t *, const int8_t *, int8_t *);

/* nn_net_forward's loop, on a kernel of the caller's choice. */
static void forward_with(bench_kernel_t kernel, const nn_net_t *net, const int8_t *in, int8_t *out)
{
    int8_t a[NN_STRIDE(NN_WIDTH_MAX)];
    int8_t b[NN_STRIDE(NN_WIDTH_MAX)];
    memset(a, 0, sizeof a);
    memcpy(a, in, net->layer[0].n_in);
    for (uint8_t l = 0; l < net->layers; ++l) {
        kernel(&net->layer[l], a, b);
        memset(a, 0, sizeof a);
        memcpy(a, b, net->layer[l].n_out);
    }
    memcpy(out, a, nn_net_outputs(net));
}

/* The naive loop over g_naive_w. */
static void naive_forward(const nn_net_t *net, const int8_t *in, int8_t *out)
{
    int8_t a[NN_WIDTH_MAX];
    int8_t b[NN_WIDTH_MAX];
    memcpy(a, in, net->layer[0].n_in);
    const int8_t *w = g_naive_w;
    for (uint8_t l = 0; l < net->layers; ++l) {
        const nn_dense_t *d = &net->layer[l];
        for (uint16_t o = 0; o < d->n_out; ++o) {
            int32_t acc = d->bias[o];
            for (uint16_t i = 0; i < d->n_in; ++i) {
                acc += (int32_t)w[i] * (int32_t)a[i];
            }
            w += d->n_in;
            const uint16_t c = d->per_channel ? o : 0u;
            b[o] = nn_requantize(acc, d->multiplier[c], d->shift[c], d->relu);
        }
        memcpy(a, b, d->n_out);
    }
    memcpy(out, a, nn_net_outputs(net));
}

static void make_naive_weights(const nn_net_t *net)
{
    int8_t *w = g_naive_w;
    for (uint8_t l = 0; l < net->layers; ++l) {
        const nn_dense_t *d = &net->layer[l];
        for (uint16_t o = 0; o < d->n_out; ++o) {
            for (uint16_t i = 0; i < d->n_in; ++i) {
                *w++ = d->weights[nn_dense_weight_offset(d->stride, d->n_out, o, i)];
            }
        }
    }
}

static void state_input(uint32_t s, int8_t *in)
{
    nn_input_from_bits(s, BENCH_NN_INPUTS, BENCH_NN_INPUT_ONE, in);
}

typedef enum bench_kernel_id { BENCH_DSP, BENCH_C, BENCH_NAIVE, BENCH_KERNEL_COUNT } bench_kernel_id_t;

/* Mean instructions of one inference on `kernel` over BENCH_NN_RUNS states. */
static uint32_t time_kernel(bench_kernel_id_t kernel, const nn_net_t *net, uint32_t *sink)
{
    int8_t scratch[NN_SCRATCH_BYTES_MAX];
    uint64_t sum = 0;
    for (uint32_t r = 0; r < BENCH_NN_RUNS; ++r) {
        int8_t in[BENCH_NN_INPUTS];
        int8_t out[BENCH_NN_OUTPUTS];
        state_input((r * BENCH_NN_STATE_STEP) % BENCH_NN_STATES, in);
        const uint32_t t0 = bench_now();
        if (kernel == BENCH_DSP) {
            (void)nn_net_forward(net, in, out, scratch, sizeof scratch);
        } else if (kernel == BENCH_C) {
            forward_with(nn_dense_s8_portable, net, in, out);
        } else {
            naive_forward(net, in, out);
        }
        sum += bench_instructions(t0, bench_now());
        *sink += (uint32_t)(uint8_t)out[0];
    }
    return (uint32_t)((sum + BENCH_NN_RUNS / 2u) / BENCH_NN_RUNS);
}

/* Every `step`-th state: nn_net_forward (the DSP path) against the naive
 * loop, and every c_step-th also against the plain-C path (ten times the
 * DSP path's cost, so a sample of states keeps the run short). */
static bool states_agree(const nn_net_t *net, uint32_t step, uint32_t c_step)
{
    int8_t scratch[NN_SCRATCH_BYTES_MAX];
    for (uint32_t s = 0; s < BENCH_NN_STATES; s += step) {
        int8_t in[BENCH_NN_INPUTS];
        int8_t a[BENCH_NN_OUTPUTS];
        int8_t b[BENCH_NN_OUTPUTS];
        int8_t c[BENCH_NN_OUTPUTS];
        state_input(s, in);
        if (!nn_net_forward(net, in, a, scratch, sizeof scratch)) {
            return false;
        }
        naive_forward(net, in, c);
        if (memcmp(a, c, sizeof a) != 0) {
            return false;
        }
        if (s % c_step == 0u) {
            forward_with(nn_dense_s8_portable, net, in, b);
            if (memcmp(a, b, sizeof a) != 0) {
                return false;
            }
        }
    }
    return true;
}

/* Random networks of other shapes, random int8 inputs: DSP == plain C. */
static bool random_nets_agree(void)
{
    uint32_t x = 99u;
    for (uint32_t n = 0; n < BENCH_NN_RANDOM_NETS; ++n) {
        nn_test_shape_t s = { .layers = (uint8_t)(1u + nn_test_rand(&x) % 4u),
                              .quant = (uint8_t)(1u + nn_test_rand(&x) % 2u),
                              .target_kind = 1u,
                              .target = "random",
                              .sequence = n + 1u };
        for (unsigned i = 0; i <= s.layers; ++i) {
            s.sizes[i] = (uint16_t)(1u + nn_test_rand(&x) % 70u);
        }
        const size_t len = nn_test_blob_write(&s, n, (uint8_t *)g_blob, sizeof g_blob);
        const nn_blob_identity_t id = nn_test_identity(&s);
        nn_net_t net;
        if (len == 0u || nn_blob_parse((const uint8_t *)g_blob, len, &id, &net, NULL) != NN_BLOB_OK) {
            return false;
        }
        int8_t scratch[NN_SCRATCH_BYTES_MAX];
        for (uint32_t k = 0; k < 16u; ++k) {
            int8_t in[NN_WIDTH_MAX];
            for (unsigned i = 0; i < s.sizes[0]; ++i) {
                in[i] = (int8_t)(uint8_t)nn_test_rand(&x);
            }
            int8_t a[NN_WIDTH_MAX];
            int8_t b[NN_WIDTH_MAX];
            (void)nn_net_forward(&net, in, a, scratch, sizeof scratch);
            forward_with(nn_dense_s8_portable, &net, in, b);
            if (memcmp(a, b, s.sizes[s.layers]) != 0) {
                return false;
            }
        }
    }
    return true;
}

static void print_figure(const char *name, uint32_t instructions, uint32_t macs, uint32_t reference)
{
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, name);
    fmt_u32(&line, instructions);
    fmt_str(&line, " instructions/inference, ");
    fmt_decimal(&line, (float)instructions / (float)macs, 2u);
    fmt_str(&line, " per multiply-add, x");
    fmt_decimal(&line, (float)instructions / (float)reference, 2u);
    fmt_str(&line, " the dsp path");
    console_line(&line);
}

int main(void)
{
    bench_systick_start();
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "swarmhh nn inference cost: mps2-an386, Fig. 6.1's 13-64-64-64-64-8 int8 network, "
                   "instructions counted by SysTick x ");
    fmt_u32(&line, BENCH_INSTRUCTIONS_PER_COUNT);
    fmt_str(&line, " (QEMU -icount shift=0); kernel path: ");
    fmt_str(&line, nn_dense_path());
    console_line(&line);

    uint32_t measured = 0;
    const bool scale_ok = bench_calibrate(&measured);
    fmt_init(&line);
    fmt_str(&line, "calibration: a ");
    fmt_u32(&line, 2u * BENCH_CALIBRATION_LOOPS);
    fmt_str(&line, "-instruction loop measured ");
    fmt_u32(&line, measured);
    fmt_str(&line, scale_ok ? " (OK: instruction counts)"
                            : " (WRONG SCALE: not run with -icount shift=0? the figures below are not instruction counts)");
    console_line(&line);

    bool ok = true;
    uint32_t sink = 0;
    for (uint8_t quant = (uint8_t)NN_BLOB_QUANT_PER_CHANNEL; quant >= (uint8_t)NN_BLOB_QUANT_PER_LAYER; --quant) {
        nn_test_shape_t s = nn_test_fig61();
        s.quant = quant;
        const size_t len = nn_test_blob_write(&s, 1u, (uint8_t *)g_blob, sizeof g_blob);
        const nn_blob_identity_t id = nn_test_identity(&s);
        nn_net_t net;
        if (len == 0u || nn_blob_parse((const uint8_t *)g_blob, len, &id, &net, NULL) != NN_BLOB_OK) {
            console_str("the benchmark's blob does not parse");
            return BOARD_EXIT_CHECK_FAILED;
        }
        make_naive_weights(&net);
        uint32_t macs = 0;
        for (uint8_t l = 0; l < net.layers; ++l) {
            macs += (uint32_t)net.layer[l].n_in * net.layer[l].n_out;
        }
        fmt_init(&line);
        fmt_str(&line, quant == (uint8_t)NN_BLOB_QUANT_PER_CHANNEL ? "per-channel" : "per-layer");
        fmt_str(&line, " requantisation, ");
        fmt_u32(&line, macs);
        fmt_str(&line, " multiply-adds, blob ");
        fmt_u32(&line, (uint32_t)len);
        fmt_str(&line, " B; mean over ");
        fmt_u32(&line, BENCH_NN_RUNS);
        fmt_str(&line, " states:");
        console_line(&line);
        const uint32_t dsp = time_kernel(BENCH_DSP, &net, &sink);
        const uint32_t c = time_kernel(BENCH_C, &net, &sink);
        const uint32_t naive = time_kernel(BENCH_NAIVE, &net, &sink);
        print_figure("  dsp   (nn_net_forward, SMLAD)       ", dsp, macs, dsp);
        print_figure("  c     (nn_dense_s8_portable)        ", c, macs, dsp);
        print_figure("  naive (row-major int8 loop)         ", naive, macs, dsp);
        /* per channel: every state; per layer: every 8th */
        const uint32_t step = quant == (uint8_t)NN_BLOB_QUANT_PER_CHANNEL ? 1u : BENCH_NN_LAYER_STEP;
        const bool same = states_agree(&net, step, BENCH_NN_C_STEP);
        ok = ok && same;
        fmt_init(&line);
        fmt_str(&line, "  dsp and naive outputs on ");
        fmt_str(&line, step == 1u ? "all " : "every 8th of ");
        fmt_u32(&line, BENCH_NN_STATES);
        fmt_str(&line, " states, dsp and c on 1 in ");
        fmt_u32(&line, BENCH_NN_C_STEP);
        fmt_str(&line, ": ");
        fmt_str(&line, same ? "identical" : "DIFFER");
        console_line(&line);
    }
    const bool random_same = random_nets_agree();
    ok = ok && random_same;
    fmt_init(&line);
    fmt_str(&line, "dsp and c outputs on ");
    fmt_u32(&line, BENCH_NN_RANDOM_NETS);
    fmt_str(&line, " random networks (1-4 layers, widths 1-70, both requantisations), 16 inputs each: ");
    fmt_str(&line, random_same ? "identical" : "DIFFER");
    console_line(&line);
    fmt_init(&line);
    fmt_str(&line, "stack=");
    fmt_u32(&line, (uint32_t)board_stack_used_bytes());
    fmt_char(&line, '/');
    fmt_u32(&line, (uint32_t)board_stack_size_bytes());
    fmt_str(&line, " B");
    console_line(&line);
    __asm__ volatile("" : : "r"(sink)); /* keep the outputs */
    return ok ? BOARD_EXIT_OK : BOARD_EXIT_CHECK_FAILED;
}
