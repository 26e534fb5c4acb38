/* Tests for proto/frame/status.c: every result code has its own name. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <string.h>

#include "swarmhh/proto/status.h"

static void test_every_status_has_a_distinct_name(void **state)
{
    (void)state;
    for (int a = 0; a < (int)PROTO_FRAME_STATUS_COUNT; a++) {
        const char *name = proto_frame_status_str((proto_frame_status_t)a);
        assert_non_null(name);
        assert_true(strlen(name) > 0);
        assert_string_not_equal(name, "unknown status");
        for (int b = 0; b < a; b++) {
            assert_string_not_equal(name, proto_frame_status_str((proto_frame_status_t)b));
        }
    }
    assert_string_equal(proto_frame_status_str(PROTO_FRAME_OK), "ok");
}

static void test_out_of_range_status_gets_a_fallback_name(void **state)
{
    (void)state;
    assert_string_equal(proto_frame_status_str(PROTO_FRAME_STATUS_COUNT), "unknown status");
    assert_string_equal(proto_frame_status_str((proto_frame_status_t)-1), "unknown status");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_status_has_a_distinct_name),
        cmocka_unit_test(test_out_of_range_status_gets_a_fallback_name),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
