/* The per-sender anti-replay window (replay.h says what and why). */
#include "swarmhh/proto/replay.h"

#include <assert.h>
#include <stddef.h>
#include <string.h>

static_assert(PROTO_REPLAY_WINDOW == 64u, "the window is one uint64_t of bits");

#define SEQUENCE_HALF 0x8000u /* counters within -SEQUENCE_HALF .. +SEQUENCE_HALF-1 of the top are inferable */

void proto_replay_init(proto_replay_t *r) { memset(r, 0, sizeof *r); }

static const proto_replay_entry_t *find(const proto_replay_t *r, uint16_t sender)
{
    for (size_t i = 0; i < PROTO_REPLAY_SENDERS_MAX; i++) {
        if (r->entry[i].used != 0u && r->entry[i].sender == sender) {
            return &r->entry[i];
        }
    }
    return NULL;
}

/* Signed distance of `counter` above e's top, modulo 2^32. */
static int64_t ahead(const proto_replay_entry_t *e, uint32_t counter)
{
    const uint32_t d = counter - e->top;
    return d < 0x80000000u ? (int64_t)d : (int64_t)d - 0x100000000ll;
}

uint32_t proto_replay_infer(const proto_replay_t *r, uint16_t sender, uint16_t sequence)
{
    const proto_replay_entry_t *e = find(r, sender);
    if (e == NULL) {
        return sequence; /* first heard: inferred against counter 0 */
    }
    const uint32_t top = e->top;
    /* The low half's distance, -32768 .. 32767, taken from the top. */
    const uint16_t d16 = (uint16_t)(sequence - (uint16_t)top);
    const int32_t d = d16 < SEQUENCE_HALF ? (int32_t)d16 : (int32_t)d16 - 0x10000;
    return top + (uint32_t)d;
}

proto_frame_status_t proto_replay_check(const proto_replay_t *r, uint16_t sender, uint32_t counter)
{
    const proto_replay_entry_t *e = find(r, sender);
    if (e == NULL) {
        return PROTO_FRAME_OK;
    }
    const int64_t a = ahead(e, counter);
    if (a > 0) {
        return PROTO_FRAME_OK;
    }
    const uint64_t age = (uint64_t)(-a);
    if (age >= PROTO_REPLAY_WINDOW || (e->seen >> age & 1u) != 0u) {
        return PROTO_FRAME_ERR_REPLAYED;
    }
    return PROTO_FRAME_OK;
}

void proto_replay_accept(proto_replay_t *r, uint16_t sender, uint32_t counter)
{
    proto_replay_entry_t *e = (proto_replay_entry_t *)find(r, sender);
    r->clock++;
    if (r->clock == 0u) {
        r->clock = 1u; /* 0 marks a free entry */
    }
    if (e == NULL) {
        e = &r->entry[0];
        for (size_t i = 0; i < PROTO_REPLAY_SENDERS_MAX; i++) {
            proto_replay_entry_t *c = &r->entry[i];
            if (c->used == 0u) {
                e = c;
                break;
            }
            if (r->clock - c->used > r->clock - e->used) {
                e = c; /* heard longest ago */
            }
        }
        e->sender = sender;
        e->top = counter;
        e->seen = 1u;
        e->used = r->clock;
        return;
    }
    const int64_t a = ahead(e, counter);
    if (a > 0) {
        e->seen = (uint64_t)a >= PROTO_REPLAY_WINDOW ? 0u : e->seen << a;
        e->seen |= 1u;
        e->top = counter;
    } else if ((uint64_t)(-a) < PROTO_REPLAY_WINDOW) {
        e->seen |= (uint64_t)1u << (uint64_t)(-a);
    }
    e->used = r->clock;
}
