/* The thesis's heuristic sets and parsing a set from configuration. */
#include "behaviours/heuristic_set.h"

#include <string.h>

static bhv_set_t make(const bhv_id_t *ids, uint8_t count)
{
    bhv_set_t s;
    memset(&s, 0, sizeof s);
    s.count = count;
    for (uint8_t i = 0; i < count; ++i) {
        s.ids[i] = ids[i];
    }
    return s;
}

bhv_set_t bhv_set_table_7_1(void)
{
    /* H0 bridging (h), H1 sweeping, H2 exploring, H3 flocking, H4 circling,
     * H5 raster (h), H6 raster (v), H7 neighbourhood search, H8 bridging (v) */
    static const bhv_id_t ids[9] = { BHV_BRIDGING_H, BHV_SWEEPING, BHV_EXPLORING,
                                     BHV_FLOCKING,   BHV_CIRCLING, BHV_RASTER_H,
                                     BHV_RASTER_V,   BHV_NEIGHBOURHOOD, BHV_BRIDGING_V };
    return make(ids, 9u);
}

bhv_set_t bhv_set_table_7_2(void)
{
    /* H0 bridging, H1 raster (h), H2 circling, H3 neighbourhood search,
     * H4 raster (v), H5 flocking, H6 sweeping, H7 exploring */
    static const bhv_id_t ids[8] = { BHV_BRIDGING_H, BHV_RASTER_H, BHV_CIRCLING,
                                     BHV_NEIGHBOURHOOD, BHV_RASTER_V, BHV_FLOCKING,
                                     BHV_SWEEPING,   BHV_EXPLORING };
    return make(ids, 8u);
}

bhv_set_t bhv_set_repository_5(void)
{
    static const bhv_id_t ids[5] = { BHV_BRIDGING_H, BHV_SWEEPING, BHV_EXPLORING,
                                     BHV_FLOCKING, BHV_CIRCLING };
    return make(ids, 5u);
}

int bhv_set_index_of(const bhv_set_t *set, bhv_id_t id)
{
    for (uint8_t i = 0; i < set->count; ++i) {
        if (set->ids[i] == id) {
            return (int)i;
        }
    }
    return -1;
}

bool bhv_set_parse(const char *spec, bhv_set_t *out)
{
    if (strcmp(spec, "9") == 0) {
        *out = bhv_set_table_7_1();
        return true;
    }
    if (strcmp(spec, "8") == 0) {
        *out = bhv_set_table_7_2();
        return true;
    }
    if (strcmp(spec, "5") == 0) {
        *out = bhv_set_repository_5();
        return true;
    }
    bhv_set_t s;
    memset(&s, 0, sizeof s);
    const char *p = spec;
    while (*p != '\0') {
        const char *comma = strchr(p, ',');
        const size_t len = comma != NULL ? (size_t)(comma - p) : strlen(p);
        char name[32];
        if (len == 0u || len >= sizeof name || s.count >= BHV_SET_MAX) {
            return false;
        }
        memcpy(name, p, len);
        name[len] = '\0';
        const bhv_id_t id = bhv_from_name(name);
        if (!bhv_heuristic(id) || bhv_set_index_of(&s, id) >= 0) { /* a set is of heuristics */
            return false;
        }
        s.ids[s.count++] = id;
        p += len;
        if (*p == ',') {
            ++p;
            if (*p == '\0') {
                return false; /* trailing comma */
            }
        }
    }
    if (s.count == 0u) {
        return false;
    }
    *out = s;
    return true;
}
