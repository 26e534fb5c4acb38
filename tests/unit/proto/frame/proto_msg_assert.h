/* Test support: field-by-field equality of two messages of one proto type,
 * as cmocka assertions (a failure names the line of the differing field). */
#ifndef SWARMHH_TESTS_PROTO_MSG_ASSERT_H
#define SWARMHH_TESTS_PROTO_MSG_ASSERT_H

#include "swarmhh/proto/payload.h"

/* Asserts that the `type` members of *want and *got are equal field by field
 * (floats and arrays bitwise). */
void proto_assert_msg_equal(proto_type_t type, const proto_msg_t *want, const proto_msg_t *got);

#endif /* SWARMHH_TESTS_PROTO_MSG_ASSERT_H */
