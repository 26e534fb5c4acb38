/* Tests for proto/frame/replay.c: the per-sender window accepts each
 * counter once, refuses old and repeated ones, infers the high half of the
 * counter across the 16-bit sequence's wrap, and forgets the sender heard
 * longest ago when the table is full. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdint.h>

#include "swarmhh/proto/replay.h"

/* Checks and, if fresh, accepts `counter` from `sender`; returns the status. */
static proto_frame_status_t offer(proto_replay_t *r, uint16_t sender, uint32_t counter)
{
    const proto_frame_status_t s = proto_replay_check(r, sender, counter);
    if (s == PROTO_FRAME_OK) {
        proto_replay_accept(r, sender, counter);
    }
    return s;
}

static void test_each_counter_is_accepted_once(void **state)
{
    (void)state;
    proto_replay_t r;
    proto_replay_init(&r);
    for (uint32_t c = 0; c < 200u; c++) {
        assert_int_equal(offer(&r, 7u, c), PROTO_FRAME_OK);
        assert_int_equal(offer(&r, 7u, c), PROTO_FRAME_ERR_REPLAYED);
    }
    /* Another sender's counters are its own. */
    assert_int_equal(offer(&r, 8u, 5u), PROTO_FRAME_OK);
}

static void test_out_of_order_counters_within_the_window_are_accepted_once(void **state)
{
    (void)state;
    proto_replay_t r;
    proto_replay_init(&r);
    assert_int_equal(offer(&r, 1u, 100u), PROTO_FRAME_OK);
    assert_int_equal(offer(&r, 1u, 100u - (PROTO_REPLAY_WINDOW - 1u)), PROTO_FRAME_OK); /* oldest still told apart */
    assert_int_equal(offer(&r, 1u, 100u - (PROTO_REPLAY_WINDOW - 1u)), PROTO_FRAME_ERR_REPLAYED);
    assert_int_equal(offer(&r, 1u, 100u - PROTO_REPLAY_WINDOW), PROTO_FRAME_ERR_REPLAYED); /* below the window */
    assert_int_equal(offer(&r, 1u, 99u), PROTO_FRAME_OK);
    assert_int_equal(offer(&r, 1u, 99u), PROTO_FRAME_ERR_REPLAYED);
    /* A jump past the whole window forgets it: the old top is now too old. */
    assert_int_equal(offer(&r, 1u, 100u + 1000u), PROTO_FRAME_OK);
    assert_int_equal(offer(&r, 1u, 100u), PROTO_FRAME_ERR_REPLAYED);
    assert_int_equal(offer(&r, 1u, 1099u), PROTO_FRAME_OK);
}

static void test_the_counter_survives_the_sequence_wrapping_from_ffff_to_0(void **state)
{
    (void)state;
    proto_replay_t r;
    proto_replay_init(&r);
    /* A sender numbering from 0xFFF0 on: the wire carries the low 16 bits only. */
    for (uint32_t c = 0xFFF0u; c < 0x10010u; c++) {
        const uint32_t inferred = proto_replay_infer(&r, 3u, (uint16_t)c);
        assert_int_equal(inferred, c);
        assert_int_equal(offer(&r, 3u, inferred), PROTO_FRAME_OK);
    }
    /* After the wrap, a frame from before it (sequence 0xFFFA) is inferred
     * as the old counter, not a new one, and refused. */
    const uint32_t old = proto_replay_infer(&r, 3u, 0xFFFAu);
    assert_int_equal(old, 0xFFFAu);
    assert_int_equal(proto_replay_check(&r, 3u, old), PROTO_FRAME_ERR_REPLAYED);
    /* Lost frames are bridged up to half the sequence space ahead. */
    assert_int_equal(proto_replay_infer(&r, 3u, (uint16_t)(0x1000Fu + 0x7FFFu)), 0x1000Fu + 0x7FFFu);
    /* A second wrap and the 32-bit counter's own wrap at 2^32. */
    proto_replay_t w;
    proto_replay_init(&w);
    proto_replay_accept(&w, 4u, 0xFFFFFFFEu);
    assert_int_equal(proto_replay_infer(&w, 4u, 0x0001u), 0x00000001u);
    assert_int_equal(offer(&w, 4u, 0x00000001u), PROTO_FRAME_OK);
    assert_int_equal(offer(&w, 4u, 0xFFFFFFFEu), PROTO_FRAME_ERR_REPLAYED);
}

static void test_an_unknown_sender_is_inferred_against_counter_0(void **state)
{
    (void)state;
    proto_replay_t r;
    proto_replay_init(&r);
    assert_int_equal(proto_replay_infer(&r, 9u, 0xFFF0u), 0xFFF0u);
    assert_int_equal(proto_replay_check(&r, 9u, 0xFFF0u), PROTO_FRAME_OK);
}

static void test_a_full_table_forgets_the_sender_heard_longest_ago(void **state)
{
    (void)state;
    proto_replay_t r;
    proto_replay_init(&r);
    for (uint16_t s = 0; s < PROTO_REPLAY_SENDERS_MAX; s++) {
        assert_int_equal(offer(&r, s, 10u), PROTO_FRAME_OK);
    }
    assert_int_equal(offer(&r, 0u, 11u), PROTO_FRAME_OK); /* sender 0 heard again: 1 is now the oldest */
    assert_int_equal(offer(&r, 1000u, 10u), PROTO_FRAME_OK);
    /* Sender 1 was forgotten (its counter 10 passes again, the stated limit);
     * sender 0 and the others were kept. */
    assert_int_equal(proto_replay_check(&r, 1u, 10u), PROTO_FRAME_OK);
    assert_int_equal(proto_replay_check(&r, 0u, 11u), PROTO_FRAME_ERR_REPLAYED);
    assert_int_equal(proto_replay_check(&r, 2u, 10u), PROTO_FRAME_ERR_REPLAYED);
    assert_int_equal(proto_replay_check(&r, 1000u, 10u), PROTO_FRAME_ERR_REPLAYED);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_counter_is_accepted_once),
        cmocka_unit_test(test_out_of_order_counters_within_the_window_are_accepted_once),
        cmocka_unit_test(test_the_counter_survives_the_sequence_wrapping_from_ffff_to_0),
        cmocka_unit_test(test_an_unknown_sender_is_inferred_against_counter_0),
        cmocka_unit_test(test_a_full_table_forgets_the_sender_heard_longest_ago),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
