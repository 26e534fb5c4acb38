/* Heuristic sets: which heuristics a learner chooses among, in the order
 * (and so with the numbering) of the thesis's tables. The hyper-heuristic
 * layer sees only positions 0..count-1 in a set; this maps them to the
 * repository's heuristics. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_SET_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_SET_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic.h"

#define BHV_SET_MAX 16u

typedef struct bhv_set {
    uint8_t count;
    bhv_id_t ids[BHV_SET_MAX];
} bhv_set_t;

/* Table 7.1: the 9-heuristic repository of the MAB hyper-heuristic (H0–H8). */
bhv_set_t bhv_set_table_7_1(void);
/* Table 7.2: the 8-heuristic repository of the Q-learners (§5.4). */
bhv_set_t bhv_set_table_7_2(void);
/* §7.1.1: the 5-heuristic repository (Table 7.1's H0–H4). */
bhv_set_t bhv_set_repository_5(void);

/* Parse a set: "9" (Table 7.1), "8" (Table 7.2), "5" (§7.1.1), or a comma
 * list of heuristic names ("exploring,circling"). Returns false, leaving
 * *out untouched, for an unknown name, one that is no heuristic (the action
 * primitive: bhv_heuristic), a repeat, an empty list or more than
 * BHV_SET_MAX entries. */
bool bhv_set_parse(const char *spec, bhv_set_t *out);

/* Position of `id` in the set, or -1. */
int bhv_set_index_of(const bhv_set_t *set, bhv_id_t id);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_SET_H */
