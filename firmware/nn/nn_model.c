/* The double-buffered model holder of nn_model.h. */
#include "nn_model.h"

#include <string.h>

bool nn_model_init(nn_model_t *m, const nn_blob_identity_t *id, uint32_t *buf_a, uint32_t *buf_b,
                   size_t cap_bytes)
{
    if (m == NULL || id == NULL || id->target == NULL || id->target[0] == '\0' || buf_a == NULL ||
        buf_b == NULL || buf_a == buf_b || id->target_kind < 1u ||
        id->target_kind >= (uint8_t)NN_BLOB_TARGET_KIND_COUNT) {
        return false;
    }
    memset(m, 0, sizeof *m);
    m->id = *id;
    m->buf[0] = buf_a;
    m->buf[1] = buf_b;
    m->cap_bytes = cap_bytes / sizeof(uint32_t) * sizeof(uint32_t);
    return true;
}

static nn_blob_status_t reject(nn_model_t *m, nn_blob_status_t status)
{
    m->rejected++;
    m->rejected_by[status]++;
    return status;
}

nn_blob_status_t nn_model_offer(nn_model_t *m, const uint8_t *blob, size_t len)
{
    if (m == NULL) {
        return NN_BLOB_ERR_ARG;
    }
    if (blob == NULL) {
        return reject(m, NN_BLOB_ERR_ARG);
    }
    if (len > m->cap_bytes) {
        return reject(m, NN_BLOB_ERR_NO_SPACE);
    }
    const uint8_t staging = (uint8_t)(m->active ^ 1u);
    m->staged = false; /* the copy below overwrites whatever was staged */
    uint8_t *dst = (uint8_t *)m->buf[staging];
    memcpy(dst, blob, len);
    nn_net_t net;
    nn_blob_header_t h;
    const nn_blob_status_t status = nn_blob_parse(dst, len, &m->id, &net, &h);
    if (status != NN_BLOB_OK) {
        return reject(m, status);
    }
    if (m->has_model && h.sequence <= m->sequence[m->active]) {
        return reject(m, NN_BLOB_ERR_STALE);
    }
    m->net[staging] = net;
    m->sequence[staging] = h.sequence;
    m->staged = true;
    m->accepted++;
    return NN_BLOB_OK;
}

bool nn_model_commit(nn_model_t *m)
{
    if (m == NULL || !m->staged) {
        return false;
    }
    m->active = (uint8_t)(m->active ^ 1u);
    m->has_model = true;
    m->staged = false;
    m->commits++;
    return true;
}

const nn_net_t *nn_model_current(const nn_model_t *m)
{
    return m != NULL && m->has_model ? &m->net[m->active] : NULL;
}

uint32_t nn_model_sequence(const nn_model_t *m)
{
    return m != NULL && m->has_model ? m->sequence[m->active] : 0u;
}
