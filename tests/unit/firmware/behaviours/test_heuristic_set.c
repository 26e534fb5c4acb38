/* Tests for firmware/behaviours/heuristic_set.c: the thesis's numbering. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "behaviours/heuristic_set.h"

static void test_table_7_1_numbers_nine_heuristics(void **state)
{
    (void)state;
    const bhv_set_t s = bhv_set_table_7_1();
    assert_int_equal(s.count, 9);
    assert_int_equal(s.ids[0], BHV_BRIDGING_H);
    assert_int_equal(s.ids[2], BHV_EXPLORING);
    assert_int_equal(s.ids[7], BHV_NEIGHBOURHOOD);
    assert_int_equal(s.ids[8], BHV_BRIDGING_V);
}

static void test_table_7_2_numbers_eight_heuristics(void **state)
{
    (void)state;
    const bhv_set_t s = bhv_set_table_7_2();
    assert_int_equal(s.count, 8);
    assert_int_equal(s.ids[0], BHV_BRIDGING_H);
    assert_int_equal(s.ids[3], BHV_NEIGHBOURHOOD);
    assert_int_equal(s.ids[5], BHV_FLOCKING);
    assert_int_equal(s.ids[7], BHV_EXPLORING);
    assert_int_equal(bhv_set_index_of(&s, BHV_SWEEPING), 6);
    assert_int_equal(bhv_set_index_of(&s, BHV_BRIDGING_V), -1);
}

static void test_five_repository_is_h0_to_h4_of_table_7_1(void **state)
{
    (void)state;
    const bhv_set_t five = bhv_set_repository_5(), nine = bhv_set_table_7_1();
    assert_int_equal(five.count, 5);
    assert_memory_equal(five.ids, nine.ids, 5 * sizeof five.ids[0]);
}

static void test_parse_accepts_table_names_and_lists(void **state)
{
    (void)state;
    bhv_set_t s;
    assert_true(bhv_set_parse("8", &s));
    assert_int_equal(s.count, 8);
    assert_true(bhv_set_parse("exploring,circling", &s));
    assert_int_equal(s.count, 2);
    assert_int_equal(s.ids[1], BHV_CIRCLING);
}

static void test_parse_rejects_bad_lists_and_leaves_the_output(void **state)
{
    (void)state;
    bhv_set_t s = bhv_set_repository_5();
    const bhv_set_t before = s;
    assert_false(bhv_set_parse("", &s));
    assert_false(bhv_set_parse("exploring,", &s));
    assert_false(bhv_set_parse("exploring,,circling", &s));
    assert_false(bhv_set_parse("exploring,exploring", &s));
    assert_false(bhv_set_parse("exploring,teleporting", &s));
    assert_false(bhv_set_parse("a_name_that_is_far_too_long_to_be_a_heuristic", &s));
    assert_memory_equal(&s, &before, sizeof s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_7_1_numbers_nine_heuristics),
        cmocka_unit_test(test_table_7_2_numbers_eight_heuristics),
        cmocka_unit_test(test_five_repository_is_h0_to_h4_of_table_7_1),
        cmocka_unit_test(test_parse_accepts_table_names_and_lists),
        cmocka_unit_test(test_parse_rejects_bad_lists_and_leaves_the_output),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
