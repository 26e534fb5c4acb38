/* Simple Random selection by multiply-shift, and the word mixer. */
#include "hh_random.h"

uint8_t hh_random_select(uint32_t random_word, uint8_t count)
{
    return (uint8_t)(((uint64_t)random_word * (uint64_t)count) >> 32);
}

uint32_t hh_random_mix(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7FEB352Du;
    x ^= x >> 15;
    x *= 0x846CA68Bu;
    x ^= x >> 16;
    return x;
}
