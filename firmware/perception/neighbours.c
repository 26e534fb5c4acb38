/* The neighbour table. */
#include "perception/neighbours.h"

void neighbours_init(neighbours_t *t)
{
    t->count = 0u;
    t->replaced = 0u;
}

void neighbours_heard(neighbours_t *t, const neighbour_t *beacon, uint32_t now_ms)
{
    neighbour_t entry = *beacon;
    entry.heard_ms = now_ms;
    uint8_t stalest = 0u;
    for (uint8_t i = 0; i < t->count; ++i) {
        if (t->n[i].id == beacon->id) {
            t->n[i] = entry;
            return;
        }
        if ((uint32_t)(now_ms - t->n[i].heard_ms) > (uint32_t)(now_ms - t->n[stalest].heard_ms)) {
            stalest = i;
        }
    }
    if (t->count < NEIGHBOURS_MAX) {
        t->n[t->count++] = entry;
        return;
    }
    t->n[stalest] = entry;
    t->replaced++;
}

void neighbours_expire(neighbours_t *t, uint32_t now_ms, uint32_t max_age_ms)
{
    uint8_t kept = 0u;
    for (uint8_t i = 0; i < t->count; ++i) {
        if ((uint32_t)(now_ms - t->n[i].heard_ms) <= max_age_ms) {
            t->n[kept++] = t->n[i];
        }
    }
    t->count = kept;
}
