/* The dense int8 layer of nn_dense.h: requantisation, the plain-C path and
 * the Cortex-M4 DSP path.
 *
 * The DSP path (ARMv7E-M, __ARM_FEATURE_DSP) takes four weights of a row
 * and four inputs per 32-bit load. SXTB16 sign-extends bytes 0 and 2 of a
 * word into two halfwords, SXTB16 with ROR #8 bytes 1 and 3; SMLAD then
 * adds both halfword products to the accumulator in one instruction. So
 * w·x over four bytes is SMLAD(sxtb16(w), sxtb16(x)) + SMLAD(sxtb16(w ror
 * 8), sxtb16(x ror 8)): the even products in one, the odd in the other,
 * the same sum in another order (integer addition: the same bits). Two
 * output rows share each input word, so a group of 4 inputs × 2 rows costs
 * 3 loads, 6 extensions and 4 SMLADs. The intrinsics are ACLE's
 * (arm_acle.h, as CMSIS's __SMLAD and __SXTB16 are); the rotated extension
 * is written as one instruction in inline assembly, since GCC 12 emits a
 * separate ROR for __sxtb16(__ror(x, 8)). */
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

int8_t nn_requantize(int32_t acc, int32_t multiplier, uint8_t shift, bool relu)
{
    const int64_t prod = (int64_t)acc * (int64_t)multiplier;
    const int64_t half = INT64_C(1) << (shift - 1u);
    const int64_t q = (prod + half) >> shift; /* ⌊(acc·M + 2^(n−1)) / 2^n⌋ */
    const int64_t lo = relu ? 0 : NN_ACT_MIN;
    if (q < lo) {
        return (int8_t)lo;
    }
    if (q > NN_ACT_MAX) {
        return (int8_t)NN_ACT_MAX;
    }
    return (int8_t)q;
}

static inline int8_t requantize_row(const nn_dense_t *l, uint16_t o, int32_t acc)
{
    const uint16_t c = l->per_channel ? o : 0u;
    return nn_requantize(acc, l->multiplier[c], l->shift[c], l->relu);
}

void nn_dense_s8_portable(const nn_dense_t *l, const int8_t *in, int8_t *out)
{
    for (uint16_t o = 0; o < l->n_out; ++o) {
        const int8_t *w = l->weights + (size_t)o * l->stride;
        int32_t acc = l->bias[o];
        for (uint16_t i = 0; i < l->n_in; ++i) {
            acc += (int32_t)w[i] * (int32_t)in[i];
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

void nn_dense_s8(const nn_dense_t *l, const int8_t *in, int8_t *out)
{
    const uint16_t stride = l->stride;
    uint16_t o = 0;
    for (; o + 1u < l->n_out; o += 2u) {
        const int8_t *w0 = l->weights + (size_t)o * stride;
        const int8_t *w1 = w0 + stride;
        int32_t a0 = l->bias[o];
        int32_t a1 = l->bias[o + 1u];
        for (uint16_t i = 0; i < stride; i += NN_ROW_ALIGN) {
            const int32_t x = load_word(in + i);
            const int32_t xe = __sxtb16(x);
            const int32_t xo = sxtb16_ror8(x);
            const int32_t u0 = load_word(w0 + i);
            const int32_t u1 = load_word(w1 + i);
            a0 = __smlad(__sxtb16(u0), xe, a0);
            a0 = __smlad(sxtb16_ror8(u0), xo, a0);
            a1 = __smlad(__sxtb16(u1), xe, a1);
            a1 = __smlad(sxtb16_ror8(u1), xo, a1);
        }
        out[o] = requantize_row(l, o, a0);
        out[o + 1u] = requantize_row(l, (uint16_t)(o + 1u), a1);
    }
    if (o < l->n_out) { /* an odd last row */
        const int8_t *w0 = l->weights + (size_t)o * stride;
        int32_t a0 = l->bias[o];
        for (uint16_t i = 0; i < stride; i += NN_ROW_ALIGN) {
            const int32_t x = load_word(in + i);
            const int32_t u0 = load_word(w0 + i);
            a0 = __smlad(__sxtb16(u0), __sxtb16(x), a0);
            a0 = __smlad(sxtb16_ror8(u0), sxtb16_ror8(x), a0);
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
