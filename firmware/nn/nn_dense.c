/* The dense int8 layer of nn_dense.h: requantisation, the plain-C path and
 * the Cortex-M4 DSP path.
 *
 * The DSP path (ARMv7E-M, __ARM_FEATURE_DSP) takes four weights of a row
 * and four inputs per 32-bit load. SXTB16 sign-extends bytes 0 and 2 of a
 * word into two halfwords, SXTB16 with ROR #8 bytes 1 and 3; SMLAD then
 * adds both halfword products to the accumulator in one instruction. So
 * w·x over four bytes is SMLAD(sxtb16(w), sxtb16(x)) + SMLAD(sxtb16(w ror
 * 8), sxtb16(x ror 8)): the even products in one, the odd in the other,
 * the same sum in another order (integer addition: the same bits). Four
 * output rows share each input word, their weights interleaved in storage
 * (nn_dense.h's layout). The intrinsics are ACLE's
 * (arm_acle.h, as CMSIS's __SMLAD and __SXTB16 are); the rotated extension
 * is written as one instruction in inline assembly, since GCC 12 emits a
 * separate ROR for __sxtb16(__ror(x, 8)), and so are SSAT and USAT, whose
 * ACLE macros in GCC 12 trip -Wsign-conversion inside themselves. */
#include "nn_dense.h"

#include <string.h>

#if defined(__ARM_FEATURE_DSP) && !defined(NN_FORCE_PORTABLE)
#define NN_DENSE_USE_DSP 1
#include <arm_acle.h>
#else
#define NN_DENSE_USE_DSP 0
#endif

/* The requantisation's shift of a negative product must be arithmetic
 * (implementation-defined in C; what GCC and Clang do). */
_Static_assert((-1 >> 1) == -1 && (INT64_C(-3) >> 1) == INT64_C(-2),
               "signed right shift must be arithmetic (floor)");

/* The requantisation of nn_dense.h, computed without a 64-bit shift when
 * n ≥ 32 (what the exporter's scales below 1/2 give): with P = acc · M =
 * hi · 2^32 + lo (0 ≤ lo < 2^32) and k = n − 32, ⌊(P + 2^(n−1)) / 2^n⌋
 * is ⌊(hi + 2^(k−1)) / 2^k⌋ for k ≥ 1 (lo < 2^32 cannot carry past a
 * multiple of 2^k·2^32) and hi + [lo ≥ 2^31] for k = 0. |hi| < 2^30, so
 * the 32-bit sums cannot overflow. n < 32 takes the 64-bit form. The
 * result is the same integer either way (test_nn_dense, and the trainer's
 * reference over every n in tests/unit/tools/train/test_quantise.cpp). */
static inline __attribute__((always_inline)) int8_t requantize(int32_t acc, int32_t multiplier, uint8_t shift,
                                                               bool relu)
{
    const int64_t prod = (int64_t)acc * (int64_t)multiplier;
    const int32_t lo_limit = relu ? 0 : NN_ACT_MIN;
    if (shift >= 32u) {
        const int32_t hi = (int32_t)(prod >> 32);
        int32_t q;
        if (shift == 32u) {
            q = hi + (int32_t)((uint32_t)(uint64_t)prod >> 31);
        } else {
            const unsigned k = shift - 32u;
            q = (hi + (INT32_C(1) << (k - 1u))) >> k;
        }
        return (int8_t)(q < lo_limit ? lo_limit : q > NN_ACT_MAX ? NN_ACT_MAX : q);
    }
    const int64_t q = (prod + (INT64_C(1) << (shift - 1u))) >> shift; /* ⌊(acc·M + 2^(n−1)) / 2^n⌋ */
    return (int8_t)(q < lo_limit ? lo_limit : q > NN_ACT_MAX ? NN_ACT_MAX : q);
}

int8_t nn_requantize(int32_t acc, int32_t multiplier, uint8_t shift, bool relu)
{
    return requantize(acc, multiplier, shift, relu);
}

static inline int8_t requantize_row(const nn_dense_t *l, uint16_t o, int32_t acc)
{
    const uint16_t c = l->per_channel ? o : 0u;
    return requantize(acc, l->multiplier[c], l->shift[c], l->relu);
}

void nn_dense_s8_portable(const nn_dense_t *l, const int8_t *in, int8_t *out)
{
    for (uint16_t o = 0; o < l->n_out; ++o) {
        int32_t acc = l->bias[o];
        for (uint16_t i = 0; i < l->n_in; ++i) {
            const int8_t w = l->weights[nn_dense_weight_offset(l->stride, l->n_out, o, i)];
            acc += (int32_t)w * (int32_t)in[i];
        }
        out[o] = requantize_row(l, o, acc);
    }
}

#if NN_DENSE_USE_DSP

static inline int32_t load_word(const int8_t *p)
{
    int32_t v;
    memcpy(&v, p, sizeof v);
    return v;
}

/* Bytes 1 and 3 of x, sign-extended into halfwords: SXTB16 x, ROR #8. */
static inline int32_t sxtb16_ror8(int32_t x)
{
    int32_t r;
    __asm__("sxtb16 %0, %1, ror #8" : "=r"(r) : "r"(x));
    return r;
}

/* Four rows per pass over the input, from one pointer into a block of
 * interleaved rows (nn_dense.h): per 4 inputs × 4 rows, 5 loads, 10
 * extensions, 8 SMLADs and the loop's compare and branch. */
_Static_assert(NN_ROW_BLOCK == 4u, "the DSP kernel accumulates four rows per pass");

static inline int32_t next_word(const int8_t **p)
{
    const int32_t v = load_word(*p);
    *p += NN_ROW_ALIGN;
    return v;
}

/* acc += w · x over four bytes. */
static inline int32_t mac4(int32_t acc, int32_t w, int32_t xe, int32_t xo)
{
    acc = __smlad(__sxtb16(w), xe, acc);
    return __smlad(sxtb16_ror8(w), xo, acc);
}

/* What every block of a layer shares. */
typedef struct dsp_layer {
    const int8_t *in;
    const int8_t *in_end;    /* in + stride */
    const int32_t *bias;
    const int32_t *mult;
    const uint8_t *shift;
    int8_t *out;
    size_t channel_step;     /* 1 per channel, 0 per layer */
    bool relu;
} dsp_layer_t;

/* requantize's result with the clamp done by the M4's saturating
 * instructions (USAT to 0 .. 127 for ReLU, SSAT to −128 .. 127), inline
 * for the exporter's usual n ≥ 33; other shifts call nn_requantize. */
static inline __attribute__((always_inline)) int8_t requantize_sat(int32_t acc, int32_t multiplier,
                                                                   uint8_t shift, bool relu)
{
    if (shift > 32u) {
        /* ⌊(hi + 2^(k−1)) / 2^k⌋ = ⌊(⌊hi / 2^(k−1)⌋ + 1) / 2⌋ (k = n − 32 ≥ 1):
         * with hi = a·2^(k−1) + b, 0 ≤ b < 2^(k−1), both are ⌊(a + 1)/2⌋. */
        const int32_t hi = (int32_t)(((int64_t)acc * (int64_t)multiplier) >> 32);
        const int32_t q = ((hi >> (shift - 33u)) + 1) >> 1;
        int32_t r;
        if (relu) {
            __asm__("usat %0, #7, %1" : "=r"(r) : "r"(q)); /* 0 .. 127 */
        } else {
            __asm__("ssat %0, #8, %1" : "=r"(r) : "r"(q)); /* −128 .. 127 */
        }
        return (int8_t)r;
    }
    return nn_requantize(acc, multiplier, shift, relu);
}

/* Outputs o .. o + 3 of the layer d describes, from the block of four
 * interleaved rows at w. A function of its own so that its loop has the
 * registers to itself (inlined into the row loop, GCC spills the
 * accumulators), and the requantisation runs once they are free. */
static __attribute__((noinline)) void dot_block(const dsp_layer_t *d, const int8_t *w, size_t o)
{
    const int32_t *const bias = d->bias + o;
    const int8_t *x = d->in;
    const int8_t *const end = d->in_end;
    int32_t a0 = bias[0];
    int32_t a1 = bias[1];
    int32_t a2 = bias[2];
    int32_t a3 = bias[3];
    do { /* stride ≥ 4: at least one word */
        const int32_t v = next_word(&x);
        const int32_t xe = __sxtb16(v);
        const int32_t xo = sxtb16_ror8(v);
        a0 = mac4(a0, next_word(&w), xe, xo);
        a1 = mac4(a1, next_word(&w), xe, xo);
        a2 = mac4(a2, next_word(&w), xe, xo);
        a3 = mac4(a3, next_word(&w), xe, xo);
    } while (x < end);
    const size_t st = d->channel_step;
    const bool relu = d->relu;
    const int32_t *const mult = d->mult + st * o;
    const uint8_t *const shift = d->shift + st * o;
    int8_t *const out = d->out + o;
    out[0] = requantize_sat(a0, mult[0], shift[0], relu);
    out[1] = requantize_sat(a1, mult[st], shift[st], relu);
    out[2] = requantize_sat(a2, mult[2u * st], shift[2u * st], relu);
    out[3] = requantize_sat(a3, mult[3u * st], shift[3u * st], relu);
}

void nn_dense_s8(const nn_dense_t *l, const int8_t *in, int8_t *out)
{
    const size_t stride = l->stride;
    const dsp_layer_t d = { .in = in, .in_end = in + stride, .bias = l->bias, .mult = l->multiplier,
                            .shift = l->shift, .out = out, .channel_step = l->per_channel ? 1u : 0u,
                            .relu = l->relu };
    const int8_t *w = l->weights; /* walks the blocks, then the last rows, in storage order */
    uint16_t o = 0;
    for (; o + NN_ROW_BLOCK <= l->n_out; o = (uint16_t)(o + NN_ROW_BLOCK)) {
        dot_block(&d, w, o);
        w += NN_ROW_BLOCK * stride;
    }
    const int8_t *const in_end = d.in_end;
    for (; o < l->n_out; ++o) { /* the last n_out mod 4 rows, row by row */
        int32_t a0 = l->bias[o];
        for (const int8_t *x = in; x < in_end;) {
            const int32_t v = next_word(&x);
            a0 = mac4(a0, next_word(&w), __sxtb16(v), sxtb16_ror8(v));
        }
        out[o] = requantize_row(l, o, a0);
    }
}

const char *nn_dense_path(void)
{
    return "dsp";
}

#else

void nn_dense_s8(const nn_dense_t *l, const int8_t *in, int8_t *out)
{
    nn_dense_s8_portable(l, in, out);
}

const char *nn_dense_path(void)
{
    return "c";
}

#endif
