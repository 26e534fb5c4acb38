/* The model a robot acts with, and the one it is being sent: two blob
 * buffers the caller owns (no heap), one active, one staging. A new blob
 * is copied into the staging buffer and validated there (nn_blob_parse:
 * validated where it will be used, so a sender's buffer changing later
 * cannot reach the network); nn_model_commit, called between ticks, makes
 * an accepted one active by flipping an index, so inference never sees a
 * half-written network. A rejected blob leaves the active model as it was
 * and is counted by its status (DESIGN.md invariant 10). Domain-free.
 *
 * Rules beyond the blob's own checks:
 *   NO_SPACE  the blob is larger than a buffer: rejected before any copy,
 *             so an accepted, not yet committed blob stays staged;
 *   STALE     its sequence is not larger than the active model's: an old
 *             or repeated model is never swapped back in.
 * Any other rejection overwrites the staging buffer: a staged blob not yet
 * committed is dropped with it (the newer offer, even a bad one, wins; the
 * active model is untouched). Of several accepted offers between two
 * commits the last is the one committed. */
#ifndef SWARMHH_FIRMWARE_NN_NN_MODEL_H
#define SWARMHH_FIRMWARE_NN_NN_MODEL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "nn_blob.h"

#define NN_MODEL_SLOTS 2u

typedef struct nn_model {
    nn_blob_identity_t id;            /* what every blob must be (texts: the caller's) */
    uint32_t *buf[NN_MODEL_SLOTS];    /* the blob buffers, cap_bytes each, 4-byte aligned */
    size_t cap_bytes;
    nn_net_t net[NN_MODEL_SLOTS];     /* each points into its own buffer */
    uint32_t sequence[NN_MODEL_SLOTS];
    uint8_t active;                   /* the slot inference reads */
    bool has_model;                   /* active holds an accepted blob */
    bool staged;                      /* the other slot holds an accepted blob not yet committed */
    uint32_t accepted;                /* offers accepted */
    uint32_t commits;                 /* swaps made */
    uint32_t rejected;                /* offers rejected, every status */
    uint32_t rejected_by[NN_BLOB_STATUS_COUNT]; /* ... by status */
} nn_model_t;

/* Start with no model. buf_a, buf_b: cap_bytes each (a multiple of 4),
 * distinct. False for a NULL pointer or an invalid identity. */
bool nn_model_init(nn_model_t *m, const nn_blob_identity_t *id, uint32_t *buf_a, uint32_t *buf_b,
                   size_t cap_bytes);

/* Offer blob[0 .. len−1]: NN_BLOB_OK if it is staged for the next commit,
 * else the reason it was rejected (counted). */
nn_blob_status_t nn_model_offer(nn_model_t *m, const uint8_t *blob, size_t len);

/* Between ticks: make a staged blob the active model. True if it swapped. */
bool nn_model_commit(nn_model_t *m);

/* The network to act with, NULL before the first commit. */
const nn_net_t *nn_model_current(const nn_model_t *m);

/* The active model's sequence number (0 with none). */
uint32_t nn_model_sequence(const nn_model_t *m);

#endif /* SWARMHH_FIRMWARE_NN_NN_MODEL_H */
