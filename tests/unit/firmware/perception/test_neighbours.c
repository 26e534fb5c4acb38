/* Tests for firmware/perception/neighbours.c. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "perception/neighbours.h"

static neighbour_t beacon(uint16_t id, float x)
{
    neighbour_t b = { .id = id, .heuristic = 3, .state = 0, .x_m = x, .y_m = 0.0f, .heading_rad = 0.0f, .heard_ms = 0u };
    return b;
}

static void test_a_beacon_adds_then_updates_its_sender(void **state)
{
    (void)state;
    neighbours_t t;
    neighbours_init(&t);
    const neighbour_t a = beacon(7, 1.0f), a2 = beacon(7, 2.0f), b = beacon(9, 5.0f);
    neighbours_heard(&t, &a, 100u);
    neighbours_heard(&t, &b, 150u);
    neighbours_heard(&t, &a2, 200u);
    assert_int_equal(t.count, 2);
    assert_int_equal(t.n[0].id, 7);
    assert_float_equal(t.n[0].x_m, 2.0f, 0.0f);
    assert_int_equal(t.n[0].heard_ms, 200u);
}

static void test_stale_entries_expire(void **state)
{
    (void)state;
    neighbours_t t;
    neighbours_init(&t);
    const neighbour_t a = beacon(1, 0.0f), b = beacon(2, 0.0f);
    neighbours_heard(&t, &a, 1000u);
    neighbours_heard(&t, &b, 1800u);
    neighbours_expire(&t, 2100u, 1000u); /* a is 1100 ms old */
    assert_int_equal(t.count, 1);
    assert_int_equal(t.n[0].id, 2);
}

static void test_a_full_table_evicts_the_stalest(void **state)
{
    (void)state;
    neighbours_t t;
    neighbours_init(&t);
    for (uint16_t i = 0; i < NEIGHBOURS_MAX; ++i) {
        const neighbour_t b = beacon((uint16_t)(i + 1u), 0.0f);
        neighbours_heard(&t, &b, (uint32_t)(100u + (i == 5u ? 0u : 10u * i + 10u)));
    }
    const neighbour_t late = beacon(99, 0.0f);
    neighbours_heard(&t, &late, 1000u);
    assert_int_equal(t.count, NEIGHBOURS_MAX);
    assert_int_equal(t.replaced, 1);
    assert_int_equal(t.n[5].id, 99); /* id 6, heard first, made room */
}

static void test_expiry_is_wrap_safe(void **state)
{
    (void)state;
    neighbours_t t;
    neighbours_init(&t);
    const neighbour_t a = beacon(1, 0.0f);
    neighbours_heard(&t, &a, 0xFFFFFF00u);
    neighbours_expire(&t, 0x00000100u, 1000u); /* 512 ms later, across the wrap */
    assert_int_equal(t.count, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_beacon_adds_then_updates_its_sender),
        cmocka_unit_test(test_stale_entries_expire),
        cmocka_unit_test(test_a_full_table_evicts_the_stalest),
        cmocka_unit_test(test_expiry_is_wrap_safe),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
