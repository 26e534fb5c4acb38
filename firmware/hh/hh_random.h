/* Simple Random heuristic selection (§4.2.4, §4.5.3: the "no learning"
 * hyper-heuristic). Domain-free (DESIGN.md invariant 1): it sees a count of
 * heuristics and a random word, and returns an index; it includes no robot,
 * behaviour or HAL header. */
#ifndef SWARMHH_FIRMWARE_HH_HH_RANDOM_H
#define SWARMHH_FIRMWARE_HH_HH_RANDOM_H

#include <stdint.h>

/* Index in [0, count) from a uniform 32-bit word, by multiply-shift:
 * floor(word · count / 2^32). Every index gets 2^32/count words, to within
 * one, so the bias is below count / 2^32. count must be ≥ 1. */
uint8_t hh_random_select(uint32_t random_word, uint8_t count);

/* A 32-bit mixer (lowbias32, a bijection) that spreads one caller word
 * into another, so one random word can feed two choices (say an ε coin
 * from its top bits, then an index). A pure function, not a source. */
uint32_t hh_random_mix(uint32_t x);

#endif /* SWARMHH_FIRMWARE_HH_HH_RANDOM_H */
