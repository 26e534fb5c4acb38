// Tests of sim_host/output/format.cpp: deterministic number text and
// heuristic labels.
#include "output/format.hpp"

extern "C" {
#include "behaviours/heuristic.h"
}

#include "output_support.hpp"

using namespace swarmhh::sim::output;

static void test_doubles_are_written_to_nine_significant_digits(void **)
{
    assert_string_equal(fmt_double(40000000 * 1e-6).c_str(), "40");  // 40.000000000000007 in binary
    assert_string_equal(fmt_double(2.576293081234).c_str(), "2.57629308");
    assert_string_equal(fmt_double(0.0).c_str(), "0");
    assert_string_equal(fmt_double(-1.5e-12).c_str(), "-1.5e-12");
    assert_string_equal(fmt_double(std::nan("")).c_str(), "nan");
    assert_string_equal(fmt_double(-HUGE_VAL).c_str(), "-inf");
}

static void test_floats_are_written_as_the_decimal_they_hold(void **)
{
    assert_string_equal(fmt_float(0.67f).c_str(), "0.67");
    assert_string_equal(fmt_float(0.1f).c_str(), "0.1");
    assert_string_equal(Json(json_float(0.67f)).dump().c_str(), "0.67");
    assert_string_equal(Json(json_double(2.98)).dump().c_str(), "2.98");
    assert_string_equal(Json(json_double(40.0)).dump().c_str(), "40.0");
    assert_string_equal(Json(json_double(1.0 / 3.0)).dump().c_str(), "0.333333333");
    assert_true(json_double(std::nan("")).is_null());
    assert_true(json_float(INFINITY).is_null());
}

static void test_heuristics_are_labelled_by_their_firmware_names(void **)
{
    assert_string_equal(heuristic_label(-1).c_str(), "none");
    assert_string_equal(heuristic_label(BHV_EXPLORING).c_str(), "exploring");
    assert_string_equal(heuristic_label(BHV_EXPLORING).c_str(), bhv_name(BHV_EXPLORING));
    assert_string_equal(heuristic_label(BHV_COUNT + 3).c_str(), std::to_string(BHV_COUNT + 3).c_str());
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_doubles_are_written_to_nine_significant_digits),
        cmocka_unit_test(test_floats_are_written_as_the_decimal_they_hold),
        cmocka_unit_test(test_heuristics_are_labelled_by_their_firmware_names),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
