// Tests of sim_host/output/progress_bar.cpp: what the bar draws, and that a
// disabled bar draws nothing.
#include "output/progress_bar.hpp"

#include "output_support.hpp"

using namespace out_test;
using swarmhh::sim::output::ProgressBar;

namespace {

std::string drawn_by(bool enabled)
{
    std::FILE *f = std::tmpfile();
    if (f == nullptr) fail_msg("tmpfile failed");
    {
        Simulation sim(quiet_config("empty_small", 2, 30.0));
        ProgressBar bar(f, enabled);
        sim.add_observer(&bar);
        sim.run();
    }
    std::rewind(f);
    std::string s;
    char buf[1024];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
    return s;
}

}  // namespace

static void test_the_bar_shows_percent_sim_time_and_real_time_factor(void **)
{
    const std::string s = drawn_by(true);
    assert_true(s.rfind("\r[", 0) == 0);                        // redraws in place
    assert_non_null(std::strstr(s.c_str(), "  0.0 %  t = 0 / 30 s"));  // at the start
    assert_non_null(std::strstr(s.c_str(), "[##############################] 100.0 %  t = 30 / 30 s"));
    assert_non_null(std::strstr(s.c_str(), "x real time"));
    assert_true(s.back() == '\n');                              // ends its line at the finish
}

static void test_a_disabled_bar_draws_nothing(void **) { assert_true(drawn_by(false).empty()); }

static void test_quiet_means_no_bar(void **) { assert_false(swarmhh::sim::output::progress_bar_wanted(true)); }

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_bar_shows_percent_sim_time_and_real_time_factor),
        cmocka_unit_test(test_a_disabled_bar_draws_nothing),
        cmocka_unit_test(test_quiet_means_no_bar),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
