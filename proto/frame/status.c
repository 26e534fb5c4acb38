/* Names of the codec result codes, for logs and test messages. */
#include "swarmhh/proto/status.h"

#include <assert.h>
#include <stddef.h>

/* Indexed by proto_frame_status_t; const, so it lives in flash. */
static const char *const status_names[] = {
    [PROTO_FRAME_OK] = "ok",
    [PROTO_FRAME_ERR_ARG] = "invalid argument",
    [PROTO_FRAME_ERR_NO_SPACE] = "output buffer too small",
    [PROTO_FRAME_ERR_OVERSIZED] = "oversized",
    [PROTO_FRAME_ERR_TRUNCATED] = "truncated",
    [PROTO_FRAME_ERR_LENGTH_MISMATCH] = "length mismatch",
    [PROTO_FRAME_ERR_CORRUPTED] = "corrupted (CRC mismatch)",
    [PROTO_FRAME_ERR_BAD_CHANNEL] = "bad channel",
    [PROTO_FRAME_ERR_UNKNOWN_TYPE] = "unknown type",
    [PROTO_FRAME_ERR_WRONG_CHANNEL] = "type on the wrong channel",
    [PROTO_FRAME_ERR_PAYLOAD] = "payload decode failed",
    [PROTO_FRAME_ERR_FIELD_RANGE] = "field out of range",
    [PROTO_FRAME_ERR_BAD_VERSION] = "unknown frame version",
    [PROTO_FRAME_ERR_BAD_MAC] = "bad MAC",
    [PROTO_FRAME_ERR_REPLAYED] = "replayed",
};
static_assert(sizeof status_names / sizeof status_names[0] == PROTO_FRAME_STATUS_COUNT,
              "every proto_frame_status_t needs a name");

const char *proto_frame_status_str(proto_frame_status_t status)
{
    if ((unsigned)status >= (unsigned)PROTO_FRAME_STATUS_COUNT || status_names[status] == NULL) {
        return "unknown status";
    }
    return status_names[status];
}
