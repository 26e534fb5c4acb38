/* What a robot knows of its neighbours: the latest beacon from each robot
 * it has heard recently, in a fixed-size table (no heap). Flocking averages
 * over it (§4.3.5); the Q-learners' state counts it (Table 5.1). */
#ifndef SWARMHH_FIRMWARE_PERCEPTION_NEIGHBOURS_H
#define SWARMHH_FIRMWARE_PERCEPTION_NEIGHBOURS_H

#include <stdbool.h>
#include <stdint.h>

#define NEIGHBOURS_MAX 16u

typedef struct neighbour {
    uint16_t id;
    int8_t heuristic;      /* Table 7.1 numbering */
    int8_t state;          /* behaviour-specific */
    float x_m;
    float y_m;
    float heading_rad;
    uint32_t heard_ms;     /* when its last beacon arrived */
} neighbour_t;

typedef struct neighbours {
    neighbour_t n[NEIGHBOURS_MAX];
    uint8_t count;
    uint32_t replaced;     /* entries evicted because the table was full */
} neighbours_t;

void neighbours_init(neighbours_t *t);

/* Record a beacon heard at now_ms: update the sender's entry, or add one;
 * a full table evicts its stalest entry. */
void neighbours_heard(neighbours_t *t, const neighbour_t *beacon, uint32_t now_ms);

/* Forget entries older than max_age_ms (wrap-safe). */
void neighbours_expire(neighbours_t *t, uint32_t now_ms, uint32_t max_age_ms);

#endif /* SWARMHH_FIRMWARE_PERCEPTION_NEIGHBOURS_H */
