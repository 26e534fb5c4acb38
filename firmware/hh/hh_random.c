/* Simple Random selection by multiply-shift. */
#include "hh_random.h"

uint8_t hh_random_select(uint32_t random_word, uint8_t count)
{
    return (uint8_t)(((uint64_t)random_word * (uint64_t)count) >> 32);
}
