/* Group decision rules of §4.2.4 and §4.4.1 as pure functions: Eq. 4.6
 * acceptance, Eq. 4.7 MAX-SUM and Eq. 4.8 MAX-MIN over a score matrix.
 * Domain-free (DESIGN.md invariant 1): counts, scores and indices only. */
#ifndef SWARMHH_FIRMWARE_HH_HH_GROUP_H
#define SWARMHH_FIRMWARE_HH_HH_GROUP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Eq. 4.6: Σ_n d_n ≥ δ, with δ read as a fraction of the N decisions
 * received: accepts ≥ δ · replies. Read literally (δ = 0.5 an absolute
 * count) a single accept among any number of rejects would pass, which
 * contradicts §4.1 and §4.4.2 ("if the majority of the group accepts").
 * With Table 4.2's δ = 0.5 this is "at least half", ties accept (the ≥ of
 * Eq. 4.6). N counts received decisions only, not the proposer's own (the
 * thesis: "N is the number of robot decisions received").
 * replies = 0: nobody objected, 0 ≥ δ·0, so it accepts; that is how a robot
 * with no neighbours in range decides alone. accepts > replies is clamped. */
bool hh_group_accepts(uint8_t accepts, uint8_t replies, float delta);

/* Eq. 4.7 MAX-SUM: argmax_k Σ_n ĥ^{nk}. Eq. 4.8 MAX-MIN: argmax_k min_n ĥ^{nk}.
 * scores[n · row_stride + c] is robot n's score of heuristic c, n < rows,
 * c < k ≤ row_stride (elements, not bytes). A tie goes, with random_ties,
 * to one of the tied columns drawn uniformly from random_word (the HAL's
 * random source through the caller; hh_bandit.h's v2 reading: with every
 * untried heuristic at HH_BANDIT_UNTRIED_VALUE, ties are the rule early on
 * and a lowest-index rule would make the repository's order the group's
 * exploration order), without it to the lowest index (v1). A NaN column
 * never wins; rows = 0 or k = 0 gives 0. */
uint8_t hh_group_max_sum(const float *scores, uint8_t rows, uint8_t k, size_t row_stride,
                         bool random_ties, uint32_t random_word);
uint8_t hh_group_max_min(const float *scores, uint8_t rows, uint8_t k, size_t row_stride,
                         bool random_ties, uint32_t random_word);

#endif /* SWARMHH_FIRMWARE_HH_HH_GROUP_H */
