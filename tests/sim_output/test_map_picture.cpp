// Tests of sim_host/output/map_picture.cpp: the pictures are read back from
// their PNG files and checked pixel by pixel against the world.
#include <cairo.h>

#include "output/map_picture.hpp"

#include "output_support.hpp"

using namespace out_test;
using namespace swarmhh::sim::output;

namespace {

struct Px {
    int r, g, b;
    int sum() const { return r + g + b; }
};

// A PNG read back from disk.
class Png {
public:
    explicit Png(const std::string &path) : s_(cairo_image_surface_create_from_png(path.c_str()))
    {
        if (cairo_surface_status(s_) != CAIRO_STATUS_SUCCESS) fail_msg("cannot read PNG %s", path.c_str());
    }
    ~Png() { cairo_surface_destroy(s_); }
    Png(const Png &) = delete;
    Png &operator=(const Png &) = delete;
    int width() const { return cairo_image_surface_get_width(s_); }
    int height() const { return cairo_image_surface_get_height(s_); }
    Px at(int x, int y) const
    {
        if (x < 0 || y < 0 || x >= width() || y >= height()) fail_msg("pixel (%d, %d) outside the picture", x, y);
        const unsigned char *d = cairo_image_surface_get_data(s_);
        const auto v = *reinterpret_cast<const uint32_t *>(d + static_cast<ptrdiff_t>(y) * cairo_image_surface_get_stride(s_) +
                                                           static_cast<ptrdiff_t>(x) * 4);
        return {static_cast<int>((v >> 16) & 0xFF), static_cast<int>((v >> 8) & 0xFF), static_cast<int>(v & 0xFF)};
    }
    // The pixel over world point (x, y) [m].
    Px at_world(const MapFrame &f, float x, float y) const
    {
        return at(static_cast<int>(std::floor(f.x_px(x))), static_cast<int>(std::floor(f.y_px(y))));
    }

private:
    cairo_surface_t *s_;
};

Px px_of(Rgb c)
{
    return {static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)), static_cast<int>(std::lround(c.b * 255))};
}

void assert_px_near(Px a, Px b, int tol)
{
    if (std::abs(a.r - b.r) > tol || std::abs(a.g - b.g) > tol || std::abs(a.b - b.b) > tol)
        fail_msg("pixel (%d, %d, %d) is not within %d of (%d, %d, %d)", a.r, a.g, a.b, tol, b.r, b.g, b.b);
}

// One robot on the first surface of `gaps` driving up (parallel to the
// gaps) at V_max for 6 s, from y = 2 to about y = 5, its LED green.
SimConfig straight_up_config(int robots = 1)
{
    SimConfig c = narrow_gaps_config(robots, 6.0);
    c.controller = "none";
    c.start_poses = {{{0.5f, 2.0f}, 1.5707964f}};
    if (robots == 2) c.start_poses.push_back({{0.5f, 7.3f}, 0.0f});  // faces the first gap (x from 1.064)
    return c;
}

void drive_up_green(Simulation &sim)
{
    sim.set_script(0, [](const hal_t *hal, uint64_t) {
        hal_led_set(hal, HAL_LED_GREEN);
        hal_motor_set(hal, kVmaxWheel, kVmaxWheel);
    });
}

}  // namespace

static void test_the_arena_longer_side_sets_the_picture_size(void **)
{
    MapStyle st = map_default_style();
    const MapFrame square = map_frame(8.0f, 8.0f, st);
    assert_int_equal(square.arena_w, 800);
    assert_int_equal(square.arena_h, 800);
    assert_int_equal(square.width, 800 + 2 * st.wall_px);
    assert_int_equal(square.height, st.title_px + 800 + 2 * st.wall_px + st.scale_px);
    assert_int_equal(square.scale_y0, st.title_px + 800 + 2 * st.wall_px);
    st.longer_side_px = 400;
    const MapFrame wide = map_frame(20.0f, 10.0f, st);
    assert_int_equal(wide.arena_w, 400);
    assert_int_equal(wide.arena_h, 200);
    assert_near(wide.px_per_m, 20.0, 1e-12);
    // World y points up, picture y down: the arena's bottom-left corner is
    // at the bottom-left of the arena rectangle.
    assert_near(wide.x_px(0.0f), wide.arena_x0, 1e-9);
    assert_near(wide.y_px(0.0f), wide.arena_y0 + wide.arena_h, 1e-9);
    assert_near(wide.y_px(10.0f), wide.arena_y0, 1e-9);
}

static void test_gaps_are_black_and_a_cleaned_path_is_lighter_than_dirt(void **)
{
    ScratchDir dir;
    Simulation sim(straight_up_config());
    drive_up_green(sim);
    MapPictures pics(dir.str(), map_default_style(), {});
    sim.add_observer(&pics);
    sim.run();

    const Png png(dir / "final.png");
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    assert_int_equal(png.width(), f.width);
    assert_int_equal(png.height(), f.height);
    assert_int_equal(png.width(), 812);

    // Gaps: black. The first gap spans x in [1.064, 1.734].
    assert_px_near(png.at_world(f, 1.40f, 4.0f), {0, 0, 0}, 0);
    assert_px_near(png.at_world(f, 1.10f, 0.5f), {0, 0, 0}, 0);
    // Untouched dirt: the ramp's dirty end, exactly.
    const Px dirty = png.at_world(f, 0.5f, 7.0f);
    assert_px_near(dirty, px_of(map_dirt_colour(1.0f)), 0);
    assert_px_near(png.at_world(f, 2.2f, 4.0f), dirty, 0);  // second surface, never visited
    // On the path (the robot is now near y = 5, 2 m away): one pass at
    // V_max took 14.9 % of the dirt (§3.2.1), so it is lighter than dirt and
    // has the ramp's colour for what is left.
    const Px cleaned = png.at_world(f, 0.5f, 3.0f);
    assert_true(cleaned.sum() > dirty.sum() + 30);
    assert_px_near(cleaned, px_of(map_dirt_colour(sim.dirt().density_at({0.5f, 3.0f}))), 1);
    // The robot: a disc filled with its LED colour, beside its heading tick.
    const Pose p = sim.robot(0).pose();
    assert_true(p.p.y > 4.5f && p.p.y < 5.5f);
    assert_px_near(png.at_world(f, p.p.x + 0.15f, p.p.y - 0.1f), px_of(map_led_colour(HAL_LED_GREEN)), 2);
    // The walls around the arena.
    assert_px_near(png.at(2, f.arena_y0 + 100), png.at(f.width - 3, f.arena_y0 + 100), 0);
    assert_true(png.at(2, f.arena_y0 + 100).sum() < 3 * 90);
}

static void test_a_fallen_robot_is_a_red_cross_where_it_fell(void **)
{
    ScratchDir dir;
    Simulation sim(straight_up_config(2));
    drive_up_green(sim);
    sim.set_script(1, constant_wheels(kVmaxWheel, kVmaxWheel));  // into the first gap
    MapPictures pics(dir.str(), map_default_style(), {});
    sim.add_observer(&pics);
    sim.run();
    assert_true(sim.robot(1).fallen());

    const Png png(dir / "final.png");
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    const Pose fell = sim.robot(1).pose();  // where it fell
    const Px centre = png.at_world(f, fell.p.x, fell.p.y);
    assert_true(centre.r > 180 && centre.g < 60 && centre.b < 60);
    // Off the cross's arms (a robot would have been drawn here): no red.
    const Px beside = png.at_world(f, fell.p.x, fell.p.y + 0.2f);
    assert_false(beside.r > 180 && beside.g < 60);
}

static void test_a_failed_robot_is_grey_and_struck_through_whatever_its_led(void **)
{
    // Both robots light green; robot 2 fails at 1 s. Robot 1 drives on.
    ScratchDir dir;
    SimConfig c = straight_up_config(2);
    c.failures.push_back({2, 1.0});
    Simulation sim(c);
    drive_up_green(sim);
    sim.set_script(1, [](const hal_t *hal, uint64_t) { hal_led_set(hal, HAL_LED_GREEN); });
    MapPictures pics(dir.str(), map_default_style(), {});
    sim.add_observer(&pics);
    sim.run();
    assert_true(sim.robot(1).failed());
    assert_true(sim.robot(1).led() == HAL_LED_GREEN || sim.robot(1).led() == HAL_LED_OFF);

    const Png png(dir / "final.png");
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    const Pose p = sim.robot(1).pose();
    // Off the slash (which runs bottom-left to top-right): the failed fill,
    // not green.
    assert_px_near(png.at_world(f, p.p.x - 0.08f, p.p.y - 0.08f + 0.16f), px_of(kMapFailedColour), 2);
    assert_px_near(png.at_world(f, p.p.x + 0.08f, p.p.y - 0.08f), px_of(kMapFailedColour), 2);
    // On the slash: the dark edge colour.
    assert_true(png.at_world(f, p.p.x + 0.05f, p.p.y + 0.05f).sum() < 3 * 80);
    // The running robot is still green.
    const Pose q = sim.robot(0).pose();
    assert_px_near(png.at_world(f, q.p.x + 0.15f, q.p.y - 0.1f), px_of(map_led_colour(HAL_LED_GREEN)), 2);
    // The title counts it.
    const std::vector<std::string> title = map_title_lines(sim);
    assert_int_equal(title.size(), 2);
    if (title[1].find("2 robots, 0 fallen, 1 failed") == std::string::npos) fail_msg("title: %s", title[1].c_str());
}

static void test_robot_outlines_sit_on_a_light_halo_that_shows_on_dirt(void **)
{
    // A robot with its LED off (outline only) standing on untouched dirt.
    ScratchDir dir;
    SimConfig c = quiet_config("empty_small", 1, 0.05);
    c.controller = "none";
    c.start_poses = {{{4.0f, 4.0f}, 0.0f}};
    Simulation sim(c);
    MapPictures pics(dir.str(), map_default_style(), {});
    sim.add_observer(&pics);
    sim.run();
    const Png png(dir / "final.png");
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    const double r_px = static_cast<double>(sim.config().body.radius_m) * f.px_per_m;
    const int cx = static_cast<int>(std::floor(f.x_px(4.0f))), cy = static_cast<int>(std::floor(f.y_px(4.0f)));
    // Walking down from the centre across the outline: a dark edge pixel
    // and, next to it, a halo pixel lighter than the dirt around.
    const Px dirt = png.at(cx, cy + static_cast<int>(r_px) + 8);
    assert_px_near(dirt, px_of(map_dirt_colour(1.0f)), 2);
    int darkest = 3 * 255, lightest = 0;
    for (int y = cy + static_cast<int>(r_px) - 3; y <= cy + static_cast<int>(r_px) + 3; ++y) {
        darkest = std::min(darkest, png.at(cx, y).sum());
        lightest = std::max(lightest, png.at(cx, y).sum());
    }
    assert_true(darkest < dirt.sum() - 40);
    assert_true(lightest > dirt.sum() + 200);
}

static void test_the_scale_bar_is_a_round_length_drawn_to_scale_below_the_arena(void **)
{
    assert_near(map_scale_bar_m(8.0f), 2.0, 1e-12);
    assert_near(map_scale_bar_m(20.0f), 5.0, 1e-12);
    assert_near(map_scale_bar_m(3.0f), 0.5, 1e-12);
    assert_near(map_scale_bar_m(40.0f), 10.0, 1e-12);
    ScratchDir dir;
    Simulation sim(straight_up_config());
    MapPictures pics(dir.str(), map_default_style(), {});
    sim.add_observer(&pics);
    sim.run();
    const Png png(dir / "final.png");
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    assert_int_equal(png.height(), f.height);
    // The bar's row in the strip below the arena: light pixels from the
    // arena's left edge for 2 m, then the strip's dark background.
    const int y = f.scale_y0 + map_default_style().scale_px / 2;
    int run = 0;
    for (int x = f.arena_x0 + 1; x < f.width && png.at(x, y).sum() > 3 * 180; ++x) run++;
    assert_true(std::abs(run - static_cast<int>(2.0 * f.px_per_m)) <= 2);
}

static void test_the_title_names_controller_and_seed_and_is_never_cut(void **)
{
    ScratchDir dir;
    SimConfig c = quiet_config("gaps_obstacles", 3, 1.0, 42);
    c.controller = "mab:rw:vote:9:ucb=all:gamma=0.5";
    Simulation sim(c);
    MapStyle st = map_default_style();
    st.longer_side_px = 200;  // a picture far narrower than the title at its full size
    MapPictures pics(dir.str(), st, {});
    sim.add_observer(&pics);
    sim.run();
    const std::vector<std::string> title = map_title_lines(sim);
    assert_string_equal(title[0].c_str(), "gaps_obstacles  |  mab:rw:vote:9:ucb=all:gamma=0.5  |  seed 42");
    if (title[1].rfind("t = 1 s  |  team cleaned ", 0) != 0) fail_msg("title: %s", title[1].c_str());
    // The text was shrunk to fit: the strip's last columns are background,
    // and there is text in it.
    const Png png(dir / "final.png");
    const Px bg = png.at(png.width() - 1, 1);
    bool text = false;
    for (int y = 0; y < st.title_px; ++y) {
        for (int x = png.width() - 4; x < png.width(); ++x) assert_px_near(png.at(x, y), bg, 0);
        for (int x = 0; x < png.width() / 2; ++x) text = text || png.at(x, y).sum() > bg.sum() + 100;
    }
    assert_true(text);
}

static void test_connected_robots_are_joined_by_a_thick_line(void **)
{
    ScratchDir dir;
    SimConfig c = quiet_config("empty_small", 2, 1.0);
    c.controller = "none";
    // Robot 0 faces robot 1, bodies 0.12 m apart: within the gripper's reach.
    c.start_poses = {{{3.0f, 4.0f}, 0.0f}, {{3.72f, 4.0f}, 0.0f}};
    Simulation sim(c);
    hal_status_t connected = HAL_ERR_INVALID;
    sim.set_script(0, [&](const hal_t *hal, uint64_t tick) {
        if (tick == 0) connected = hal_gripper_connect(hal);
    });
    MapPictures pics(dir.str(), map_default_style(), {});
    sim.add_observer(&pics);
    sim.run();
    assert_int_equal(connected, HAL_OK);
    assert_int_equal(sim.robot(0).gripping(), 1);

    const Png png(dir / "final.png");
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    const Vec2 a = sim.robot(0).pose().p, b = sim.robot(1).pose().p;
    const Px link = png.at_world(f, 0.5f * (a.x + b.x), 0.5f * (a.y + b.y) + 0.03f);
    assert_true(link.r > 200 && link.g > 100 && link.g < 180 && link.b < 60);  // orange
    // Not joined: the same place shows dirt.
    ScratchDir dir2;
    SimConfig c2 = c;
    Simulation apart(c2);
    MapPictures pics2(dir2.str(), map_default_style(), {});
    apart.add_observer(&pics2);
    apart.run();
    const Png png2(dir2 / "final.png");
    assert_px_near(png2.at_world(f, 0.5f * (a.x + b.x), 0.5f * (a.y + b.y) + 0.03f), px_of(map_dirt_colour(1.0f)), 0);
}

static void test_trajectories_are_drawn_only_when_asked(void **)
{
    ScratchDir with, without;
    MapStyle st = map_default_style();
    st.trajectories = true;
    for (int k = 0; k < 2; ++k) {
        Simulation sim(straight_up_config());
        drive_up_green(sim);
        MapPictures pics(k == 0 ? with.str() : without.str(), k == 0 ? st : map_default_style(), {});
        sim.add_observer(&pics);
        sim.run();
        if (k == 0) {
            assert_int_equal(pics.trajectories().size(), 1);
            assert_int_equal(pics.trajectories()[0].size(), 7);  // t = 0, 1, ..., 6 s
        }
    }
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    const Png a(with / "final.png"), b(without / "final.png");
    // The path runs up x = 0.5 m: in the first palette colour (blue) there.
    bool blue = false;
    const int y = static_cast<int>(f.y_px(3.0f));
    for (int x = static_cast<int>(f.x_px(0.5f)) - 1; x <= static_cast<int>(f.x_px(0.5f)) + 1; ++x) {
        const Px p = a.at(x, y);
        blue = blue || (p.b > p.r + 20);
        const Px q = b.at(x, y);
        assert_true(q.r >= q.b);  // sand or brown without trajectories
    }
    assert_true(blue);
}

static void test_snapshots_are_written_when_the_time_comes(void **)
{
    ScratchDir dir;
    Simulation sim(straight_up_config());
    drive_up_green(sim);
    MapPictures pics(dir.str(), map_default_style(), {4.0, 0.0, 2.5});
    sim.add_observer(&pics);
    while (sim.ticks() < sim.total_ticks()) {
        sim.tick();
        if (sim.time_s() < 2.5 - 1e-9) assert_false(exists(dir / "snapshot_0000002.500s.png"));
    }
    sim.finish();
    const std::vector<std::string> want = {"final.png", "snapshot_0000000s.png", "snapshot_0000002.500s.png",
                                           "snapshot_0000004s.png"};
    assert_true(list_dir(dir.str()) == want);  // and no temporary files
    assert_true(pics.written() == std::vector<std::string>({"snapshot_0000000s.png", "snapshot_0000002.500s.png",
                                                            "snapshot_0000004s.png", "final.png"}));
    // At t = 0 nothing is cleaned; at 4 s the path is.
    const MapFrame f = map_frame(8.0f, 8.0f, map_default_style());
    const Png t0(dir / "snapshot_0000000s.png"), t4(dir / "snapshot_0000004s.png");
    assert_px_near(t0.at_world(f, 0.5f, 1.3f), px_of(map_dirt_colour(1.0f)), 0);
    assert_true(t4.at_world(f, 0.5f, 2.6f).sum() > t0.at_world(f, 0.5f, 2.6f).sum() + 30);
    assert_string_equal(snapshot_name(600.0).c_str(), "snapshot_0000600s.png");
    assert_string_equal(snapshot_name(12.5).c_str(), "snapshot_0000012.500s.png");
}

static void test_the_same_state_renders_the_same_bytes(void **)
{
    ScratchDir a, b;
    for (const std::string &d : {a.str(), b.str()}) {
        Simulation sim(quiet_config("gaps_obstacles", 3, 20.0, 9));
        MapStyle st = map_default_style();
        st.trajectories = true;
        MapPictures pics(d, st, {10.0});
        sim.add_observer(&pics);
        sim.run();
    }
    for (const char *name : {"final.png", "snapshot_0000010s.png"}) assert_true(read_file(a / name) == read_file(b / name));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_arena_longer_side_sets_the_picture_size),
        cmocka_unit_test(test_gaps_are_black_and_a_cleaned_path_is_lighter_than_dirt),
        cmocka_unit_test(test_a_fallen_robot_is_a_red_cross_where_it_fell),
        cmocka_unit_test(test_a_failed_robot_is_grey_and_struck_through_whatever_its_led),
        cmocka_unit_test(test_robot_outlines_sit_on_a_light_halo_that_shows_on_dirt),
        cmocka_unit_test(test_the_scale_bar_is_a_round_length_drawn_to_scale_below_the_arena),
        cmocka_unit_test(test_the_title_names_controller_and_seed_and_is_never_cut),
        cmocka_unit_test(test_connected_robots_are_joined_by_a_thick_line),
        cmocka_unit_test(test_trajectories_are_drawn_only_when_asked),
        cmocka_unit_test(test_snapshots_are_written_when_the_time_comes),
        cmocka_unit_test(test_the_same_state_renders_the_same_bytes),
    };
    const int failed = cmocka_run_group_tests(tests, nullptr, nullptr);
    release_picture_caches();  // so LeakSanitizer sees fontconfig's caches freed
    return failed;
}
