/* One dense layer of the int8 fixed-point MLP (DESIGN.md invariant 6: the
 * network runs in integers), in the form of CMSIS-NN's s8 fully-connected
 * kernel: a reference C path that the host runs and a Cortex-M4 path on the
 * DSP extension's SMLAD, selected at compile time, that must give the same
 * bits. Domain-free: no robot header, no heap, no state.
 *
 * Quantisation scheme (symmetric, no zero points):
 *   real x  = s_x · q_x      activations, q_x int8
 *   real w  = s_w · q_w      weights, q_w int8, s_w per layer or per output
 *   real b  = s_x · s_w · q_b  bias, q_b int32
 *   acc[o]  = q_b[o] + Σ_i q_w[o][i] · q_x[i]          (int32, exact)
 *   q_y[o]  = clamp(⌊(acc[o] · M + 2^(n−1)) / 2^n⌋, lo, 127)
 * where M (1 .. 2^31 − 1) and n (NN_SHIFT_MIN .. NN_SHIFT_MAX) are the
 * fixed-point form of s_x · s_w / s_y, chosen by the exporter; the product
 * is formed in 64 bits, so the one rounding is round-half-up (towards +∞)
 * of the exact quotient. lo is 0 with ReLU (ReLU and the clamp are one
 * step), −128 without. Per-layer requantisation uses M[0], n[0] for every
 * output; per-output-channel uses M[o], n[o].
 *
 * Bounds that keep every step exact: |q_b| ≤ NN_BIAS_MAX and n_in ≤
 * NN_WIDTH_MAX make |acc| ≤ 2^30 + 256 · 128 · 128 < 2^31 (no int32
 * overflow, and SMLAD never saturates: it does not, it wraps and sets Q);
 * |acc · M| < 2^62 and 2^(n−1) ≤ 2^61 keep the 64-bit sum in range. The
 * blob validator (nn_blob.h) enforces them; the kernel assumes them.
 *
 * Weight layout. A row is stride S = NN_STRIDE(n_in) bytes: n_in weights
 * and zero padding to a whole word (so a 4-byte step never needs a tail,
 * and whatever the input holds in its padding multiplies by 0). Rows come
 * in blocks of NN_ROW_BLOCK = 4: in each of the ⌊n_out/4⌋ full blocks the
 * four rows' words are interleaved, weight (o, i) at
 *   4S·⌊o/4⌋ + 16·⌊i/4⌋ + 4·(o mod 4) + (i mod 4),
 * so that one pointer walks the four rows a pass of the DSP kernel
 * accumulates (a row-major layout needs four pointers, which the M4's
 * registers cannot hold beside the accumulators); the last n_out mod 4
 * rows follow row by row, (o, i) at S·o + i. nn_dense_weight_offset gives
 * both. The input must be readable for S bytes; no pointer needs any
 * alignment (word reads go through memcpy, which the M4, whose LDR allows
 * unaligned addresses, does in one instruction). */
#ifndef SWARMHH_FIRMWARE_NN_NN_DENSE_H
#define SWARMHH_FIRMWARE_NN_NN_DENSE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define NN_WIDTH_MAX 256u               /* most inputs or outputs of a layer */
#define NN_ROW_ALIGN 4u                 /* a weight row's bytes are a multiple of this */
#define NN_ROW_BLOCK 4u                 /* rows interleaved word by word (the layout above) */
#define NN_STRIDE(n) ((((size_t)(n)) + NN_ROW_ALIGN - 1u) / NN_ROW_ALIGN * NN_ROW_ALIGN)
#define NN_BIAS_MAX (INT32_C(1) << 30)  /* |q_b| bound that rules out int32 overflow */
#define NN_SHIFT_MIN 1u                 /* n: 2^(n−1) must be an integer */
#define NN_SHIFT_MAX 62u                /* n: 2^(n−1) + |acc · M| < 2^63 */
#define NN_ACT_MAX 127                  /* int8 activation ceiling */
#define NN_ACT_MIN (-128)               /* int8 floor without ReLU */

/* One layer, pointing at storage the caller owns (a validated blob). */
typedef struct nn_dense {
    uint16_t n_in;                /* inputs, 1 .. NN_WIDTH_MAX */
    uint16_t n_out;               /* outputs, 1 .. NN_WIDTH_MAX */
    uint16_t stride;              /* NN_STRIDE(n_in): bytes per weight row */
    bool per_channel;             /* M[o], n[o] per output, else M[0], n[0] for all */
    bool relu;                    /* ReLU (clamp at 0), else clamp at −128 */
    const int8_t *weights;        /* n_out · stride, in the layout above */
    const int32_t *bias;          /* n_out, q_b */
    const int32_t *multiplier;    /* n_out or 1: M, 1 .. 2^31 − 1 */
    const uint8_t *shift;         /* n_out or 1: n, NN_SHIFT_MIN .. NN_SHIFT_MAX */
} nn_dense_t;

/* Where weight (o, i) of a layer with this stride and n_out rows is,
 * from the start of its weights (the layout above). */
static inline size_t nn_dense_weight_offset(size_t stride, size_t n_out, size_t o, size_t i)
{
    const size_t blocked = n_out / NN_ROW_BLOCK * NN_ROW_BLOCK;
    if (o < blocked) {
        return NN_ROW_BLOCK * stride * (o / NN_ROW_BLOCK) + NN_ROW_BLOCK * NN_ROW_ALIGN * (i / NN_ROW_ALIGN) +
               NN_ROW_ALIGN * (o % NN_ROW_BLOCK) + i % NN_ROW_ALIGN;
    }
    return stride * o + i;
}

/* q_y of one accumulator (the header's formula). */
int8_t nn_requantize(int32_t acc, int32_t multiplier, uint8_t shift, bool relu);

/* out[0 .. n_out−1] = the layer of in[0 .. stride−1], on the path this build
 * selects: nn_dense_path() names it ("dsp" on a core with the DSP extension,
 * "c" elsewhere or when NN_FORCE_PORTABLE is defined). out must not overlap in. */
void nn_dense_s8(const nn_dense_t *layer, const int8_t *in, int8_t *out);

/* The plain-C path, always built (the host's path, and what the DSP path
 * is checked against on the board). */
void nn_dense_s8_portable(const nn_dense_t *layer, const int8_t *in, int8_t *out);

/* Which path nn_dense_s8 is: "dsp" or "c". */
const char *nn_dense_path(void);

#endif /* SWARMHH_FIRMWARE_NN_NN_DENSE_H */
