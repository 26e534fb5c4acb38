/* Test support: one sample message per proto type with every field set to a
 * distinctive non-zero, in-range value, so a codec that drops, swaps or
 * truncates a field shows. Shared by the unit tests and the fuzz seed writer. */
#ifndef SWARMHH_TESTS_PROTO_SAMPLES_H
#define SWARMHH_TESTS_PROTO_SAMPLES_H

#include "swarmhh/proto/payload.h"

/* Number of distinct samples proto_sample() makes per type. */
#define PROTO_SAMPLE_VARIANTS 3u

/* Fills *out with sample `variant` (0 .. PROTO_SAMPLE_VARIANTS-1) of `type`;
 * the member of *out named by `type` is set, the rest of *out is zero. Every
 * sample passes proto_payload_validate. */
void proto_sample(proto_type_t type, unsigned variant, proto_msg_t *out);

/* The lowercase name of a type, for test messages ("voting", ...). */
const char *proto_sample_type_name(proto_type_t type);

#endif /* SWARMHH_TESTS_PROTO_SAMPLES_H */
