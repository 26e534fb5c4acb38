/* Eq. 4.6 acceptance and the Eq. 4.7 / 4.8 knowledge-sharing selections. */
#include "hh_group.h"

#include "hh_random.h"

bool hh_group_accepts(uint8_t accepts, uint8_t replies, float delta)
{
    if (accepts > replies) {
        accepts = replies;
    }
    /* Eq. 4.6 with δ a fraction of the N received decisions. */
    return (float)accepts >= delta * (float)replies;
}

/* Column c's value under a rule: the sum (Eq. 4.7) or the minimum (Eq. 4.8). */
static float hh_group_column(const float *scores, uint8_t rows, size_t row_stride,
                             uint8_t c, bool use_min)
{
    float v = scores[c];
    for (uint8_t n = 1; n < rows; ++n) {
        const float s = scores[(size_t)n * row_stride + c];
        if (use_min) {
            v = (s < v || s != s) ? s : v; /* a NaN entry makes the column NaN */
        } else {
            v += s;
        }
    }
    return v;
}

static uint8_t hh_group_argmax(const float *scores, uint8_t rows, uint8_t k, size_t row_stride,
                               bool use_min, bool random_ties, uint32_t random_word)
{
    if (rows == 0u || k == 0u) {
        return 0u;
    }
    uint8_t best = 0u;
    float best_v = hh_group_column(scores, rows, row_stride, 0u, use_min);
    uint8_t ties = 1u;
    for (uint8_t c = 1; c < k; ++c) {
        const float v = hh_group_column(scores, rows, row_stride, c, use_min);
        if (v > best_v || (best_v != best_v && v == v)) { /* strict: ties keep the lower index */
            best = c;
            best_v = v;
            ties = 1u;
        } else if (v == best_v) {
            ties++;
        }
    }
    if (!random_ties || ties < 2u) {
        return best;
    }
    uint8_t nth = hh_random_select(random_word, ties); /* which of the tied columns */
    for (uint8_t c = best; c < k; ++c) {
        if (hh_group_column(scores, rows, row_stride, c, use_min) == best_v) {
            if (nth == 0u) {
                return c;
            }
            nth--;
        }
    }
    return best;
}

uint8_t hh_group_max_sum(const float *scores, uint8_t rows, uint8_t k, size_t row_stride,
                         bool random_ties, uint32_t random_word)
{
    return hh_group_argmax(scores, rows, k, row_stride, false, random_ties, random_word); /* Eq. 4.7 */
}

uint8_t hh_group_max_min(const float *scores, uint8_t rows, uint8_t k, size_t row_stride,
                         bool random_ties, uint32_t random_word)
{
    return hh_group_argmax(scores, rows, k, row_stride, true, random_ties, random_word); /* Eq. 4.8 */
}
