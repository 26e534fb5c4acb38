// SIL: which docked lines cross which gaps, on each backend. A scripted,
// rigid line of n robots (welded at d = 0.745 m, the firmware's d_dock)
// is driven square across one gap of width w. Box2D's rule holds a member
// over a gap while any member's centre is on a surface: the line crosses
// iff w < (n − 1) · d. On ODE the line is one rigid body standing on the
// parts of its bases over a surface: it tips once its centre of mass
// ((n − 1) · d / 2 behind the head) is past the near edge before the head's
// base (radius r) reaches the far one, so it crosses iff
// w < r + (n − 1) · d / 2 (0.67, 1.05, 1.42, 1.79 m for n = 2..5).
// The table is printed (docs/physics.md); the assertions keep 5 cm clear
// of each boundary.
#include <cstdio>

#include "sil_support.hpp"

using namespace sil;

namespace {

constexpr float kSpacing_m = 0.745f;  // firmware's d_dock (line.c), inside the gripper's reach
constexpr float kSpeed_mps = 0.25f;   // a line's speed (line.c)
constexpr float kMargin_m = 0.05f;

struct Crossing {
    bool crossed;  // every member on the far surface
    int falls;
};

Crossing drive_line_across(int n, float gap_m)
{
    SimConfig c = quiet_config("gaps", n, 60.0);
    c.scenario.width_m = 14.0f;
    c.scenario.height_m = 6.0f;
    c.scenario.gaps = 1;
    c.scenario.gap_width_m = gap_m;
    c.controller = "none";
    Simulation probe(c);
    const GapStrip g = probe.layout().gaps.at(0);
    // Robot n−1 is the head, 0.35 m short of the gap; each robot grips the one ahead.
    for (int i = 0; i < n; ++i)
        c.start_poses.push_back({{g.lo - 0.35f - static_cast<float>(n - 1 - i) * kSpacing_m, 3.0f}, 0.0f});
    Simulation s(c);
    const float w = kSpeed_mps / HAL_WHEEL_RADIUS_M;
    for (int i = 0; i < n; ++i) {
        const bool grips = i + 1 < n;
        s.set_script(i, [grips, w](const hal_t *hal, uint64_t tick) {
            if (tick == 0 && grips) assert_int_equal(hal_gripper_connect(hal), HAL_OK);
            hal_motor_set(hal, w, w);
        });
    }
    // Until the tail is 0.4 m past the far edge.
    const double t_end = (0.35 + gap_m + (n - 1) * kSpacing_m + 0.4) / kSpeed_mps + 2.0;
    run_until(s, t_end);
    bool all = true;
    for (int i = 0; i < n; ++i) all = all && s.robot(i).alive() && s.layout().surface_index(s.robot(i).pose().p) == 1;
    return {all, s.falls()};
}

}  // namespace

static void test_which_lines_cross_which_gaps(void **)
{
    const float gaps[] = {0.5f, 0.6f, 0.67f, 0.7f, 0.8f, 0.9f, 1.0f, 1.1f, 1.2f};
    std::printf("%s: line of n crosses a gap of w [m] (x: crossed, F: a member fell, -: neither)\n  n ",
                backend().c_str());
    for (float w : gaps) std::printf("%6.2f", static_cast<double>(w));
    std::printf("\n");
    for (int n = 2; n <= 5; ++n) {
        std::printf("  %d ", n);
        const float limit = on_ode() ? HAL_BODY_RADIUS_M + static_cast<float>(n - 1) * kSpacing_m / 2.0f
                                     : static_cast<float>(n - 1) * kSpacing_m;
        for (float w : gaps) {
            const Crossing x = drive_line_across(n, w);
            std::printf("%6s", x.crossed ? "x" : (x.falls > 0 ? "F" : "-"));
            std::fflush(stdout);
            if (w < limit - kMargin_m) {
                assert_true(x.crossed);
                assert_int_equal(x.falls, 0);
            }
            if (w > limit + kMargin_m) {
                assert_false(x.crossed);
                assert_true(x.falls > 0);
            }
        }
        std::printf("\n");
    }
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_which_lines_cross_which_gaps),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
