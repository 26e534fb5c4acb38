/* Tests for firmware/robot/controller_spec.c: every form of the
 * controller grammar (q:actions too), every error with the simulator's
 * text, and format∘parse giving back the same controller. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "robot/controller_spec.h"

#define WHY_CAP 512u

/* Every implemented heuristic, as an unknown name's message lists them. */
#define NAMES "; heuristic names: bridging_h, sweeping, exploring, flocking, circling, raster_h, raster_v, neighbourhood, bridging_v"

/* Parse spec into a default config; returns the result, with the message. */
static controller_spec_result_t parse(const char *spec, robot_config_t *cfg, char why[WHY_CAP])
{
    *cfg = robot_default_config();
    return controller_spec_parse(spec, cfg, why, WHY_CAP);
}

/* spec must be refused with exactly `expected`, leaving the config as it was. */
static void expect_error(const char *spec, const char *expected)
{
    robot_config_t cfg = robot_default_config();
    const robot_config_t before = cfg;
    char why[WHY_CAP];
    assert_int_equal(controller_spec_parse(spec, &cfg, why, sizeof why), CONTROLLER_SPEC_INVALID);
    assert_string_equal(why, expected);
    assert_memory_equal(&cfg, &before, sizeof cfg);
}

static void test_fixed_name_runs_that_heuristic(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    assert_int_equal(parse("fixed:circling", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_FIXED);
    assert_int_equal(cfg.heuristic, BHV_CIRCLING);
}

static void test_random_defaults_to_table_7_1_and_takes_a_set(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    const bhv_set_t nine = bhv_set_table_7_1(), eight = bhv_set_table_7_2();
    assert_int_equal(parse("random", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_RANDOM);
    assert_int_equal(cfg.set.count, nine.count);
    assert_memory_equal(cfg.set.ids, nine.ids, nine.count * sizeof nine.ids[0]);

    assert_int_equal(parse("random:8", &cfg, why), CONTROLLER_SPEC_OK);
    assert_memory_equal(cfg.set.ids, eight.ids, eight.count * sizeof eight.ids[0]);

    assert_int_equal(parse("random:exploring,circling,sweeping", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.set.count, 3);
    assert_int_equal(cfg.set.ids[0], BHV_EXPLORING);
    assert_int_equal(cfg.set.ids[2], BHV_SWEEPING);
}

static void test_mab_alone_is_rw_vote_nine_with_the_callers_gamma_and_ucb(void **state)
{
    (void)state;
    robot_config_t cfg = robot_default_config();
    cfg.set = bhv_set_repository_5();             /* mab resets the set to 9 */
    cfg.mab.decision.select = HH_SELECT_GR;       /* ... and the methods to rw, vote */
    cfg.mab.decision.decide = HH_DECIDE_MAXMIN;
    cfg.mab.bandit.gamma = 0.25f;                 /* ... but keeps γ and the UCB reading */
    cfg.mab.bandit.ucb_every_arm = true;
    char why[WHY_CAP];
    assert_int_equal(controller_spec_parse("mab", &cfg, why, sizeof why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_MAB);
    assert_int_equal(cfg.set.count, 9);
    assert_int_equal(cfg.mab.decision.select, HH_SELECT_RW);
    assert_int_equal(cfg.mab.decision.decide, HH_DECIDE_VOTE);
    assert_true(cfg.mab.bandit.gamma == 0.25f);
    assert_true(cfg.mab.bandit.ucb_every_arm);
}

static void test_mab_options_in_any_order(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    assert_int_equal(parse("mab:ucb=all:5:maxsum:gamma=0.5:sr", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.mab.decision.select, HH_SELECT_SR);
    assert_int_equal(cfg.mab.decision.decide, HH_DECIDE_MAXSUM);
    assert_int_equal(cfg.set.count, 5);
    assert_true(cfg.mab.bandit.gamma == 0.5f);
    assert_true(cfg.mab.bandit.ucb_every_arm);

    assert_int_equal(parse("mab:gr:maxmin:exploring,flocking:ucb=ran", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.mab.decision.select, HH_SELECT_GR);
    assert_int_equal(cfg.mab.decision.decide, HH_DECIDE_MAXMIN);
    assert_int_equal(cfg.set.count, 2);
    assert_int_equal(cfg.set.ids[1], BHV_FLOCKING);
    assert_false(cfg.mab.bandit.ucb_every_arm);
    assert_false(cfg.mab.teaming); /* sharing only when named */

    assert_int_equal(parse("mab:share:rw:vote:8", &cfg, why), CONTROLLER_SPEC_OK);
    assert_true(cfg.mab.teaming);
    assert_int_equal(cfg.set.count, 8);
}

/* Every field of two bandit configurations (not memcmp: the struct has
 * padding bytes whose values are indeterminate). */
static void assert_bandit_config_equal(const hh_bandit_config_t *a, const hh_bandit_config_t *b)
{
    assert_true(a->theta == b->theta && a->alpha == b->alpha && a->beta == b->beta && a->gamma == b->gamma);
    assert_true(a->initial_score == b->initial_score && a->initial_jitter == b->initial_jitter);
    assert_int_equal(a->theta_on_previous, b->theta_on_previous);
    assert_int_equal(a->ties_random, b->ties_random);
    assert_int_equal(a->ucb_every_arm, b->ucb_every_arm);
}

/* readings=v1 is every field of today's bandit (hh_bandit_legacy_config, f
 * over V_max, ucb=ran); v3 is the default; an explicit ucb= applies over the
 * bundle whichever comes first. */
static void test_readings_select_the_bundle_and_ucb_applies_over_it(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    const hh_bandit_config_t v1 = hh_bandit_legacy_config();
    assert_int_equal(parse("mab:readings=v1", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_V1);
    assert_bandit_config_equal(&cfg.mab.bandit, &v1);
    assert_true(cfg.mab.reward_scale_mps == HAL_V_MAX_MPS);

    assert_int_equal(parse("mab", &cfg, why), CONTROLLER_SPEC_OK); /* the default is v3 */
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_V3);
    const hh_bandit_config_t v3 = hh_bandit_default_config();
    assert_bandit_config_equal(&cfg.mab.bandit, &v3);
    assert_true(!cfg.mab.bandit.theta_on_previous && cfg.mab.bandit.ties_random && cfg.mab.bandit.ucb_every_arm);
    assert_true(cfg.mab.reward_scale_mps == CTRL_MAB_PERCENT_SCALE_MPS);
    assert_true(cfg.mab.bandit.initial_score == 1.0f && cfg.mab.bandit.initial_jitter == 0.0f);

    assert_int_equal(parse("mab:readings=v2", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_V2);
    assert_true(cfg.mab.bandit.theta_on_previous && cfg.mab.bandit.ties_random && cfg.mab.bandit.ucb_every_arm);
    assert_true(cfg.mab.reward_scale_mps == CTRL_MAB_PERCENT_SCALE_MPS);
    assert_true(cfg.mab.bandit.initial_score == 25.0f && cfg.mab.bandit.initial_jitter == 25.0f);
    assert_true(cfg.mab.bandit.theta == 0.29f && cfg.mab.bandit.gamma == 0.9f); /* Table 4.2 in all */

    assert_int_equal(parse("mab:ucb=all:readings=v1", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_V1);
    assert_true(cfg.mab.bandit.ucb_every_arm);
    assert_int_equal(parse("mab:readings=v2:ucb=ran", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_V2);
    assert_false(cfg.mab.bandit.ucb_every_arm);

    /* Initial scores with a jitter no bundle has: still v2 (the initial
     * scores are not part of the bundle's identity), but no spec can name
     * them (h0= sets equal scores only). */
    cfg.mab.bandit.initial_jitter = 1.0f;
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_V2);
    assert_false(controller_spec_format(&cfg, text, sizeof text));
    /* No bundle at all: v1's f scale with random ties. */
    assert_int_equal(parse("mab:readings=v1", &cfg, why), CONTROLLER_SPEC_OK);
    cfg.mab.bandit.ties_random = true;
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_COUNT);
    assert_false(controller_spec_format(&cfg, text, sizeof text));
}

static void test_none_runs_no_firmware_and_leaves_the_config(void **state)
{
    (void)state;
    robot_config_t cfg = robot_default_config();
    const robot_config_t before = cfg;
    char why[WHY_CAP];
    assert_int_equal(controller_spec_parse("none", &cfg, why, sizeof why), CONTROLLER_SPEC_NONE);
    assert_memory_equal(&cfg, &before, sizeof cfg);
}

static void test_every_error_has_the_simulators_text(void **state)
{
    (void)state;
    expect_error("teleport", "'teleport' is not one of: fixed:NAME, random[:SET], mab[:OPTIONS], q[:OPTIONS], q:actions[:OPTIONS], "
                 "dqn[:OPTIONS], dqn:actions[:OPTIONS], host[:SET], host:actions, none");
    expect_error("", "'' is not one of: fixed:NAME, random[:SET], mab[:OPTIONS], q[:OPTIONS], q:actions[:OPTIONS], "
                 "dqn[:OPTIONS], dqn:actions[:OPTIONS], host[:SET], host:actions, none");
    expect_error("mabx", "'mabx' is not one of: fixed:NAME, random[:SET], mab[:OPTIONS], q[:OPTIONS], q:actions[:OPTIONS], "
                 "dqn[:OPTIONS], dqn:actions[:OPTIONS], host[:SET], host:actions, none");
    expect_error("fixed:teleporting", "no heuristic named 'teleporting'" NAMES);
    expect_error("fixed:", "no heuristic named ''" NAMES);
    expect_error("random:", "'' is not a heuristic set (9, 8, 5 or a comma list of names)");
    expect_error("random:7", "'7' is not a heuristic set (9, 8, 5 or a comma list of names)");
    expect_error("random:exploring,", "'exploring,' is not a heuristic set (9, 8, 5 or a comma list of names): "
                                      "an empty name (a comma too many?)");
    expect_error("mab:xx", "mab: 'xx' is not a selection (sr, gr, rw), a decision (vote, maxsum, maxmin), a "
                           "heuristic set (9, 8, 5 or a comma list of names), gamma=G, h0=X, rounds=N, ucb=ran|all, readings=v1|v2|v3 or share");
    expect_error("mab:", "mab: '' is not a selection (sr, gr, rw), a decision (vote, maxsum, maxmin), a "
                         "heuristic set (9, 8, 5 or a comma list of names), gamma=G, h0=X, rounds=N, ucb=ran|all, readings=v1|v2|v3 or share");
    expect_error("mab:rw:gr", "mab: two selection methods given ('gr')");
    expect_error("mab:vote:maxsum", "mab: two decision methods given ('maxsum')");
    expect_error("mab:9:5", "mab: two heuristic sets given ('5')");
    expect_error("mab:share:8:share", "mab: two share options given ('share')");
    expect_error("mab:9:xx", "mab: two heuristic sets given ('xx')"); /* the kind is counted first */
    expect_error("mab:ucb=all:ucb=ran", "mab: two ucb readings given ('ucb=ran')");
    expect_error("mab:gamma=1:gamma=2", "mab: two gammas given ('gamma=2')");
    expect_error("mab:readings=v1:readings=v2", "mab: two readings bundles given ('readings=v2')");
    expect_error("mab:readings=v4", "mab: 'readings=v4': readings must be v1, v2 or v3");
    expect_error("mab:readings=", "mab: 'readings=': readings must be v1, v2 or v3");
    expect_error("mab:gamma=-1", "mab: 'gamma=-1': gamma must be a number in [0, 10]");
    expect_error("mab:gamma=x", "mab: 'gamma=x': gamma must be a number in [0, 10]");
    expect_error("mab:gamma=", "mab: 'gamma=': gamma must be a number in [0, 10]");
    expect_error("mab:gamma=10.5", "mab: 'gamma=10.5': gamma must be a number in [0, 10]");
    expect_error("mab:gamma=0.1234567891", "mab: 'gamma=0.1234567891': gamma must be a number in [0, 10]");
}

static void test_an_unknown_name_is_answered_with_the_closest_and_every_name(void **state)
{
    (void)state;
    expect_error("fixed:explore", "no heuristic named 'explore' (did you mean 'exploring'?)" NAMES);
    expect_error("fixed:raster", "no heuristic named 'raster' (did you mean 'raster_h'?)" NAMES);
    expect_error("fixed:Circling", "no heuristic named 'Circling' (did you mean 'circling'?)" NAMES);
    /* In a set: the item that is wrong is named, not only the whole list. */
    expect_error("random:exploring,foo", "'exploring,foo' is not a heuristic set (9, 8, 5 or a comma list of "
                                         "names): no heuristic named 'foo'" NAMES);
    expect_error("random:exploring,circlng", "'exploring,circlng' is not a heuristic set (9, 8, 5 or a comma list "
                                             "of names): no heuristic named 'circlng' (did you mean 'circling'?)" NAMES);
    expect_error("random:exploring,exploring", "'exploring,exploring' is not a heuristic set (9, 8, 5 or a comma "
                                               "list of names): 'exploring' is named twice");
    expect_error("mab:rw:exploring,foo", "mab: 'exploring,foo' is not a heuristic set (9, 8, 5 or a comma list of "
                                         "names): no heuristic named 'foo'" NAMES);
    expect_error("mab:explore", "mab: 'explore' is not a selection (sr, gr, rw), a decision (vote, maxsum, maxmin), a "
                                "heuristic set (9, 8, 5 or a comma list of names), gamma=G, h0=X, rounds=N, ucb=ran|all, "
                                "readings=v1|v2|v3 or share (did you mean the heuristic 'exploring'?)");
}

static void test_a_long_unknown_name_is_quoted_cut_and_the_message_fits(void **state)
{
    (void)state;
    /* 40 letters: quoted to CONTROLLER_SPEC_NAME_MAX - 1, and the longest
     * set message still arrives whole in strlen(spec) + WHY_EXTRA. */
    const char *spec = "mab:rw:exploring,sweeping,aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
    const size_t cap = strlen(spec) + CONTROLLER_SPEC_WHY_EXTRA;
    char *why = malloc(cap);
    assert_non_null(why);
    robot_config_t cfg = robot_default_config();
    assert_int_equal(controller_spec_parse(spec, &cfg, why, cap), CONTROLLER_SPEC_INVALID);
    assert_non_null(strstr(why, "no heuristic named 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa'")); /* 31 */
    assert_non_null(strstr(why, "neighbourhood, bridging_v")); /* the end arrived */
    assert_true(strlen(why) + 1u < cap);
    free(why);
}

static void test_a_long_message_is_cut_to_the_buffer_and_terminated(void **state)
{
    (void)state;
    robot_config_t cfg = robot_default_config();
    char why[8];
    memset(why, 'x', sizeof why);
    assert_int_equal(controller_spec_parse("fixed:teleporting", &cfg, why, sizeof why), CONTROLLER_SPEC_INVALID);
    assert_string_equal(why, "no heur");
    assert_int_equal(controller_spec_parse("bogus", &cfg, NULL, 0u), CONTROLLER_SPEC_INVALID);
}

static void test_spec_length_plus_extra_holds_any_message(void **state)
{
    (void)state;
    /* The longest fixed text quotes one option of the spec. */
    const char *spec = "mab:this-is-no-option-at-all";
    const size_t cap = strlen(spec) + CONTROLLER_SPEC_WHY_EXTRA;
    char *why = malloc(cap);
    assert_non_null(why);
    robot_config_t cfg = robot_default_config();
    assert_int_equal(controller_spec_parse(spec, &cfg, why, cap), CONTROLLER_SPEC_INVALID);
    assert_non_null(strstr(why, "ucb=ran|all, readings=v1|v2|v3 or share")); /* the end arrived */
    free(why);
}

/* The decimal reader rounds as a correctly rounding strtof does. */
static void test_gamma_is_the_float_strtof_gives(void **state)
{
    (void)state;
    const char *texts[] = { "0", "0.9", "0.5", "1", "10", "2.5", ".5", "5.", "0.1", "0.3", "3.14159265",
                            "0.000000001", "9.999999999", "7.123456789", "0.333333333", "1.000000059",
                            "1.000000060", "0.100000001", "00000000000000000000009" };
    for (size_t i = 0; i < sizeof texts / sizeof texts[0]; ++i) {
        char spec[64];
        snprintf(spec, sizeof spec, "mab:gamma=%s", texts[i]);
        robot_config_t cfg;
        char why[WHY_CAP];
        assert_int_equal(parse(spec, &cfg, why), CONTROLLER_SPEC_OK);
        const float want = strtof(texts[i], NULL);
        assert_memory_equal(&cfg.mab.bandit.gamma, &want, sizeof want);
    }
    /* Every 9-decimal step near 1, where ties and near-ties of float are dense. */
    for (unsigned k = 0; k < 2000u; ++k) {
        char number[32], spec[64];
        snprintf(number, sizeof number, "1.%09u", 99000000u + k * 3u);
        snprintf(spec, sizeof spec, "mab:gamma=%s", number);
        robot_config_t cfg;
        char why[WHY_CAP];
        assert_int_equal(parse(spec, &cfg, why), CONTROLLER_SPEC_OK);
        const float want = strtof(number, NULL);
        assert_memory_equal(&cfg.mab.bandit.gamma, &want, sizeof want);
    }
}

static void expect_format(const robot_config_t *cfg, const char *expected)
{
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_true(controller_spec_format(cfg, text, sizeof text));
    assert_string_equal(text, expected);
}

static void test_format_writes_the_canonical_spec(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    assert_int_equal(parse("fixed:raster_v", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "fixed:raster_v");
    assert_int_equal(parse("random", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "random:9");
    assert_int_equal(parse("random:circling,exploring", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "random:circling,exploring");
    assert_int_equal(parse("mab", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v3"); /* Table 4.2's γ, v3 */
    assert_int_equal(parse("mab:rw:vote:9:ucb=ran:gamma=0.5", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.5:ucb=ran:readings=v3");
    assert_int_equal(parse("mab:rw:vote:9:readings=v2", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v2");
    assert_int_equal(parse("mab:gr:maxmin:8:gamma=10:readings=v1", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "mab:gr:maxmin:8:gamma=10:ucb=ran:readings=v1");
    assert_int_equal(parse("mab:sr:maxsum:exploring,circling,neighbourhood:gamma=0.000000001", &cfg, why),
                     CONTROLLER_SPEC_OK);
    expect_format(&cfg, "mab:sr:maxsum:exploring,circling,neighbourhood:gamma=0.000000001:ucb=all:readings=v3");
    assert_int_equal(parse("mab:share:rw:vote:8", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "mab:rw:vote:8:gamma=0.9:ucb=all:readings=v3:share");
}

/* The controller fields the spec names compare equal after a round trip. */
static void assert_same_controller(const robot_config_t *a, const robot_config_t *b)
{
    assert_int_equal(a->controller, b->controller);
    if (a->controller == ROBOT_CTRL_FIXED) {
        assert_int_equal(a->heuristic, b->heuristic);
        return;
    }
    assert_int_equal(a->set.count, b->set.count);
    assert_memory_equal(a->set.ids, b->set.ids, a->set.count * sizeof a->set.ids[0]);
    if (a->controller == ROBOT_CTRL_MAB) {
        assert_int_equal(a->mab.decision.select, b->mab.decision.select);
        assert_int_equal(a->mab.decision.decide, b->mab.decision.decide);
        assert_memory_equal(&a->mab.bandit.gamma, &b->mab.bandit.gamma, sizeof a->mab.bandit.gamma);
        assert_int_equal(a->mab.bandit.ucb_every_arm, b->mab.bandit.ucb_every_arm);
        assert_int_equal(ctrl_mab_readings_of(&a->mab), ctrl_mab_readings_of(&b->mab));
    }
}

static void test_parse_of_format_gives_back_the_controller(void **state)
{
    (void)state;
    const char *specs[] = { "fixed:bridging_h", "fixed:neighbourhood", "random", "random:5",
                            "random:sweeping,raster_h,bridging_v", "mab", "mab:sr:maxmin:9",
                            "mab:gr:maxsum:9", "mab:rw:maxsum:5", "mab:gr:vote:8",
                            "mab:rw:vote:9:ucb=all:gamma=0.5", "mab:gamma=0.1", "mab:gamma=3.333333333",
                            "mab:gamma=9.999999999", "mab:gamma=0.000123457:flocking,circling",
                            "mab:readings=v1", "mab:readings=v1:ucb=all", "mab:ucb=ran:readings=v2:gr",
                            "mab:readings=v3:ucb=ran" };
    for (size_t i = 0; i < sizeof specs / sizeof specs[0]; ++i) {
        robot_config_t first, again;
        char why[WHY_CAP], text[CONTROLLER_SPEC_TEXT_MAX], text_again[CONTROLLER_SPEC_TEXT_MAX];
        assert_int_equal(parse(specs[i], &first, why), CONTROLLER_SPEC_OK);
        assert_true(controller_spec_format(&first, text, sizeof text));
        assert_int_equal(parse(text, &again, why), CONTROLLER_SPEC_OK);
        assert_same_controller(&first, &again);
        assert_true(controller_spec_format(&again, text_again, sizeof text_again));
        assert_string_equal(text, text_again); /* canonical: a fixed point */
    }
}

static void test_format_refuses_what_has_no_spec(void **state)
{
    (void)state;
    robot_config_t cfg = robot_default_config();
    char text[CONTROLLER_SPEC_TEXT_MAX];
    cfg.controller = ROBOT_CTRL_MAB;
    cfg.mab.bandit.gamma = 11.0f;
    assert_false(controller_spec_format(&cfg, text, sizeof text));
    assert_string_equal(text, "");
    cfg.mab.bandit.gamma = 0.9f;
    cfg.set.count = 0u;
    assert_false(controller_spec_format(&cfg, text, sizeof text));
    cfg.controller = ROBOT_CTRL_COUNT;
    assert_false(controller_spec_format(&cfg, text, sizeof text));
    cfg.controller = ROBOT_CTRL_FIXED;
    cfg.heuristic = BHV_COUNT;
    assert_false(controller_spec_format(&cfg, text, sizeof text));
    cfg.heuristic = BHV_EXPLORING;
    char small[6]; /* "fixed:exploring" does not fit */
    assert_false(controller_spec_format(&cfg, small, sizeof small));
    assert_string_equal(small, "");
}

/* CONTROLLER_SPEC_TEXT_MAX assumes names shorter than CONTROLLER_SPEC_NAME_MAX. */
static void test_the_longest_spec_fits_text_max(void **state)
{
    (void)state;
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_MAB;
    cfg.mab.decision.decide = HH_DECIDE_MAXSUM;
    cfg.mab.bandit.gamma = 7.123456789f;
    cfg.set.count = 0u;
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        assert_non_null(bhv_name((bhv_id_t)i));
        assert_true(strlen(bhv_name((bhv_id_t)i)) < CONTROLLER_SPEC_NAME_MAX);
        if (bhv_heuristic((bhv_id_t)i)) { /* a set of the action primitive has no spec */
            cfg.set.ids[cfg.set.count++] = (bhv_id_t)i;
        }
    }
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_true(controller_spec_format(&cfg, text, sizeof text));
    assert_true(strlen(text) < CONTROLLER_SPEC_TEXT_MAX);
}

/* The fields a spec sets, and the reward's, compared one by one (a struct's
 * padding bytes are not copied by assignment, so memory compares may differ). */
static void assert_same_spec_fields(const robot_config_t *a, const robot_config_t *b)
{
    assert_int_equal(a->controller, b->controller);
    assert_int_equal(a->heuristic, b->heuristic);
    assert_int_equal(a->set.count, b->set.count);
    assert_memory_equal(a->set.ids, b->set.ids, a->set.count * sizeof a->set.ids[0]);
    assert_int_equal(a->mab.decision.select, b->mab.decision.select);
    assert_int_equal(a->mab.decision.decide, b->mab.decision.decide);
    assert_memory_equal(&a->mab.bandit.gamma, &b->mab.bandit.gamma, sizeof a->mab.bandit.gamma);
    assert_int_equal(a->mab.bandit.ucb_every_arm, b->mab.bandit.ucb_every_arm);
    assert_memory_equal(&a->mab.bandit.initial_score, &b->mab.bandit.initial_score, sizeof(float));
    assert_memory_equal(&a->mab.bandit.initial_jitter, &b->mab.bandit.initial_jitter, sizeof(float));
    assert_int_equal(a->reward.interval_ms, b->reward.interval_ms);
    assert_int_equal(a->q.teaming, b->q.teaming);
    assert_int_equal(a->q.advising, b->q.advising);
    assert_true(a->q.table.alpha == b->q.table.alpha && a->q.table.gamma == b->q.table.gamma);
    assert_true(a->q.table.epsilon0 == b->q.table.epsilon0 && a->q.table.q_initial == b->q.table.q_initial);
    assert_int_equal(a->q.table.decay, b->q.table.decay);
    assert_int_equal(a->reward.motion, b->reward.motion);
    assert_int_equal(a->reward.check_updates, b->reward.check_updates);
    assert_int_equal(a->reward.credit_min_ms, b->reward.credit_min_ms);
    assert_float_equal(a->reward.cleaned_m2_per_m, b->reward.cleaned_m2_per_m, 0.0f);
    assert_float_equal(a->reward.max_step_m, b->reward.max_step_m, 0.0f);
    assert_float_equal(a->reward.check_slack_m, b->reward.check_slack_m, 0.0f);
}

/* ":reward=R" ends any controller's spec and sets only the reward reading
 * (robot/reward.h); without it the caller's reading stays; format writes it
 * back only when it is not the default, so older specs keep their text. */
static void test_every_controller_takes_a_trailing_reward_reading(void **state)
{
    (void)state;
    robot_config_t cfg, plain;
    char why[WHY_CAP];
    assert_int_equal(parse("fixed:circling:reward=gps", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_FIXED);
    assert_int_equal(cfg.heuristic, BHV_CIRCLING);
    assert_int_equal(cfg.reward.motion, REWARD_MOTION_GPS_STEP);
    expect_format(&cfg, "fixed:circling:reward=gps");
    /* Nothing else differs from the spec without it. */
    assert_int_equal(parse("fixed:circling", &plain, why), CONTROLLER_SPEC_OK);
    assert_int_equal(plain.reward.motion, REWARD_MOTION_ODOMETRY_GPS);
    plain.reward.motion = REWARD_MOTION_GPS_STEP;
    assert_same_spec_fields(&cfg, &plain);

    assert_int_equal(parse("random:reward=odometry", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_RANDOM);
    assert_int_equal(cfg.set.count, 9);
    assert_int_equal(cfg.reward.motion, REWARD_MOTION_ODOMETRY);
    expect_format(&cfg, "random:9:reward=odometry");
    assert_int_equal(parse("random:exploring,circling:reward=gps", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.set.count, 2);
    assert_int_equal(cfg.reward.motion, REWARD_MOTION_GPS_STEP);
    assert_int_equal(parse("mab:gr:maxsum:reward=gps", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_MAB);
    assert_int_equal(cfg.mab.decision.select, HH_SELECT_GR);
    assert_int_equal(cfg.reward.motion, REWARD_MOTION_GPS_STEP);
    expect_format(&cfg, "mab:gr:maxsum:9:gamma=0.9:ucb=all:readings=v3:reward=gps");
    assert_int_equal(parse("mab:reward=odometry_gps", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v3"); /* the default is not written */

    /* Without the option the caller's reading stays. */
    cfg = robot_default_config();
    cfg.reward.motion = REWARD_MOTION_GPS_STEP;
    assert_int_equal(controller_spec_parse("fixed:sweeping", &cfg, why, sizeof why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.reward.motion, REWARD_MOTION_GPS_STEP);

    /* Round trip: the canonical text with the option parses to itself. */
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_int_equal(parse("mab:sr:maxmin:5:reward=odometry", &cfg, why), CONTROLLER_SPEC_OK);
    assert_true(controller_spec_format(&cfg, text, sizeof text));
    assert_int_equal(parse(text, &plain, why), CONTROLLER_SPEC_OK);
    assert_same_spec_fields(&cfg, &plain);

    expect_error("fixed:circling:reward=wheels",
                 "'reward=wheels': the reward reading is one of gps, odometry, odometry_gps");
    expect_error("fixed:circling:reward=", "'reward=': the reward reading is one of gps, odometry, odometry_gps");
    expect_error("fixed:reward=gps", "'fixed' is not one of: fixed:NAME, random[:SET], mab[:OPTIONS], q[:OPTIONS], q:actions[:OPTIONS], "
                 "dqn[:OPTIONS], dqn:actions[:OPTIONS], host[:SET], host:actions, none");
    /* Only as the last part: elsewhere it is no mab option. */
    assert_int_equal(parse("mab:reward=gps:gr", &cfg, why), CONTROLLER_SPEC_INVALID);
}

/* rounds=N sets voting's cap (hh_decision.h max_rounds) in [1, 65535], is
 * refused with the reason for anything else or for a score-exchange method,
 * and is written back only when it is not the default 32 (older specs keep
 * their text). */
static void test_rounds_sets_votings_cap_within_its_limits(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    assert_int_equal(hh_decision_default_config().max_rounds, 32u);
    assert_int_equal(parse("mab:rw:vote:9", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.mab.decision.max_rounds, 32u);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v3");
    assert_int_equal(parse("mab:rw:vote:9:rounds=4096", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.mab.decision.max_rounds, 4096u);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v3:rounds=4096");
    assert_int_equal(parse("mab:rounds=65535:gr", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.mab.decision.max_rounds, 65535u);
    assert_int_equal(cfg.mab.decision.select, HH_SELECT_GR);
    expect_format(&cfg, "mab:gr:vote:9:gamma=0.9:ucb=all:readings=v3:rounds=65535");
    assert_int_equal(parse("mab:rounds=1:reward=gps", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.mab.decision.max_rounds, 1u);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v3:rounds=1:reward=gps");
    /* format∘parse gives the cap back */
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_int_equal(parse("mab:vote:rounds=777", &cfg, why), CONTROLLER_SPEC_OK);
    assert_true(controller_spec_format(&cfg, text, sizeof text));
    robot_config_t again;
    assert_int_equal(parse(text, &again, why), CONTROLLER_SPEC_OK);
    assert_int_equal(again.mab.decision.max_rounds, 777u);

    static const char *const bad[] = { "mab:rounds=0", "mab:rounds=65536", "mab:rounds=", "mab:rounds=-3",
                                       "mab:rounds=12x", "mab:rounds= 5", "mab:rounds=99999999999" };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        char expected[WHY_CAP];
        snprintf(expected, sizeof expected,
                 "mab: '%s': rounds (voting's cap on rejected rounds before the candidate is forced) "
                 "must be a whole number in [1, 65535]",
                 bad[i] + strlen("mab:"));
        expect_error(bad[i], expected);
    }
    expect_error("mab:rounds=5:rounds=6", "mab: two rounds caps given ('rounds=6')");
    expect_error("mab:maxsum:rounds=64", "mab: rounds=N caps voting's rounds; maxsum and maxmin decide in one window");
    expect_error("mab:rounds=64:maxmin", "mab: rounds=N caps voting's rounds; maxsum and maxmin decide in one window");
}

/* The longest canonical voting spec (every heuristic, rounds=65535 and a
 * reward reading) fits CONTROLLER_SPEC_TEXT_MAX. */
static void test_the_longest_voting_spec_with_rounds_fits_text_max(void **state)
{
    (void)state;
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_MAB;
    cfg.mab.decision.decide = HH_DECIDE_VOTE;
    cfg.mab.decision.max_rounds = 65535u;
    cfg.mab.bandit.gamma = 7.123456789f;
    cfg.mab.bandit.initial_score = 9.123456789f; /* h0=, the longest */
    cfg.reward.motion = REWARD_MOTION_ODOMETRY_GPS == reward_default_config().motion ? REWARD_MOTION_ODOMETRY
                                                                                    : REWARD_MOTION_ODOMETRY_GPS;
    cfg.set.count = 0u;
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        if (bhv_heuristic((bhv_id_t)i)) {
            cfg.set.ids[cfg.set.count++] = (bhv_id_t)i;
        }
    }
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_true(controller_spec_format(&cfg, text, sizeof text));
    assert_non_null(strstr(text, ":rounds=65535"));
    assert_non_null(strstr(text, ":h0=9.12345"));
    assert_true(strlen(text) < CONTROLLER_SPEC_TEXT_MAX);
}

/* h0=X sets every heuristic's initial score to X with no jitter, over any
 * bundle (v2's random scores too); format writes it back only when the
 * initial scores are not the bundle's. */
static void test_h0_sets_every_initial_score_over_the_bundle(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    assert_int_equal(parse("mab:h0=4", &cfg, why), CONTROLLER_SPEC_OK);
    assert_true(cfg.mab.bandit.initial_score == 4.0f && cfg.mab.bandit.initial_jitter == 0.0f);
    assert_int_equal(ctrl_mab_readings_of(&cfg.mab), CTRL_MAB_READINGS_V3); /* still v3 */
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v3:h0=4");
    assert_int_equal(parse("mab:h0=0.25:readings=v2:gr", &cfg, why), CONTROLLER_SPEC_OK);
    assert_true(cfg.mab.bandit.initial_score == 0.25f && cfg.mab.bandit.initial_jitter == 0.0f);
    assert_true(cfg.mab.bandit.theta_on_previous); /* v2's θ, h0's scores */
    expect_format(&cfg, "mab:gr:vote:9:gamma=0.9:ucb=all:readings=v2:h0=0.25");
    assert_int_equal(parse("mab:h0=1", &cfg, why), CONTROLLER_SPEC_OK); /* v3's own value */
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=all:readings=v3");
    assert_int_equal(parse("mab:readings=v1:h0=0", &cfg, why), CONTROLLER_SPEC_OK);
    assert_true(cfg.mab.bandit.initial_score == 0.0f);
    expect_format(&cfg, "mab:rw:vote:9:gamma=0.9:ucb=ran:readings=v1:h0=0");
    /* A bandit initialised from it starts every heuristic at X. */
    hh_bandit_t b;
    assert_int_equal(parse("mab:readings=v2:h0=7.5", &cfg, why), CONTROLLER_SPEC_OK);
    hh_bandit_init(&b, &cfg.mab.bandit, 9u, 0xDEADBEEFu);
    for (uint8_t i = 0; i < 9u; ++i) {
        assert_float_equal(hh_bandit_score(&b, i), 7.5f, 0.0f);
    }
    expect_error("mab:h0=11", "mab: 'h0=11': h0 (every heuristic's initial score, in the reward's unit) must be "
                              "a number in [0, 10]");
    expect_error("mab:h0=-1", "mab: 'h0=-1': h0 (every heuristic's initial score, in the reward's unit) must be "
                              "a number in [0, 10]");
    expect_error("mab:h0=", "mab: 'h0=': h0 (every heuristic's initial score, in the reward's unit) must be "
                            "a number in [0, 10]");
    expect_error("mab:h0=1:h0=2", "mab: two initial scores given ('h0=2')");
}

static void test_q_alone_is_table_5_2_over_table_7_2_with_teams(void **state)
{
    (void)state;
    robot_config_t cfg;
    char why[WHY_CAP];
    assert_int_equal(parse("q", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_Q);
    const bhv_set_t t72 = bhv_set_table_7_2();
    assert_int_equal(cfg.set.count, t72.count);
    assert_memory_equal(cfg.set.ids, t72.ids, t72.count * sizeof t72.ids[0]);
    assert_int_equal(cfg.reward.interval_ms, 40000); /* the caller's: the run sets 1 s (§5.5.1) */
    assert_true(cfg.q.teaming);
    assert_false(cfg.q.advising);
    assert_true(cfg.q.table.alpha == 0.01f && cfg.q.table.gamma == 0.7f && cfg.q.table.epsilon0 == 0.5f);
    expect_format(&cfg, "q:8:alpha=0.01:gamma=0.7:epsilon=0.5");
}

static void test_q_options_in_any_order_and_back(void **state)
{
    (void)state;
    robot_config_t cfg, again;
    char why[WHY_CAP];
    assert_int_equal(parse("q:advise:exploring,circling:gamma=0.9:alpha=0.1:alone:epsilon=0.25:q0=2.5:decay=sub",
                           &cfg, why),
                     CONTROLLER_SPEC_OK);
    assert_true(cfg.q.advising);
    assert_false(cfg.q.teaming);
    assert_int_equal(cfg.set.count, 2);
    assert_true(cfg.q.table.alpha == 0.1f && cfg.q.table.gamma == 0.9f && cfg.q.table.epsilon0 == 0.25f);
    assert_true(cfg.q.table.q_initial == 2.5f);
    assert_int_equal(cfg.q.table.decay, HH_QTABLE_DECAY_SUBTRACTIVE);
    const char *canon = "q:exploring,circling:alpha=0.1:gamma=0.9:epsilon=0.25:q0=2.5:decay=sub:alone:advise";
    expect_format(&cfg, canon);
    assert_int_equal(parse(canon, &again, why), CONTROLLER_SPEC_OK);
    assert_same_spec_fields(&cfg, &again);
    assert_int_equal(parse("q:q0=40", &cfg, why), CONTROLLER_SPEC_OK); /* an optimistic start, above γ's range */
    assert_true(cfg.q.table.q_initial == 40.0f);
    expect_format(&cfg, "q:8:alpha=0.01:gamma=0.7:epsilon=0.5:q0=40");
    assert_int_equal(parse("q:q0=999.5", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "q:8:alpha=0.01:gamma=0.7:epsilon=0.5:q0=999.5");
    assert_int_equal(parse("q:9:reward=gps", &cfg, why), CONTROLLER_SPEC_OK);
    expect_format(&cfg, "q:9:alpha=0.01:gamma=0.7:epsilon=0.5:reward=gps");
    /* The hold (controller/q.h): whole seconds, default 180 (not written), 0 off. */
    assert_int_equal(parse("q", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.q.hold_max_ms, 180000);
    assert_int_equal(parse("q:hold=60:alone", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.q.hold_max_ms, 60000);
    expect_format(&cfg, "q:8:alpha=0.01:gamma=0.7:epsilon=0.5:hold=60:alone");
    assert_int_equal(parse("q:8:alpha=0.01:gamma=0.7:epsilon=0.5:hold=60:alone", &again, why), CONTROLLER_SPEC_OK);
    assert_same_spec_fields(&cfg, &again);
    assert_int_equal(parse("q:hold=0", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.q.hold_max_ms, 0);
    expect_format(&cfg, "q:8:alpha=0.01:gamma=0.7:epsilon=0.5:hold=0");
    cfg.q.hold_max_ms = 1500u; /* not whole seconds: no spec for it */
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_false(controller_spec_format(&cfg, text, sizeof text));
}

static void test_q_errors_name_the_option(void **state)
{
    (void)state;
    expect_error("q:alpha=0", "q: 'alpha=0': alpha (the learning rate) must be a number in (0, 1]");
    expect_error("q:alpha=1.5", "q: 'alpha=1.5': alpha (the learning rate) must be a number in (0, 1]");
    expect_error("q:gamma=1", "q: 'gamma=1': gamma (the discount factor) must be a number in [0, 1)");
    expect_error("q:epsilon=x", "q: 'epsilon=x': epsilon (the initial exploration factor) must be a number in [0, 1]");
    expect_error("q:q0=1001", "q: 'q0=1001': q0 (every Q's initial value, in the reward's unit) must be a number in [0, 1000]");
    expect_error("q:advise:advise", "q: 'advise' is given twice (or a second heuristic set)");
#define HOLD_MSG "hold (the longest hold of an engaged heuristic, in seconds; 0: none) must be a whole number in [0, 1000]"
    expect_error("q:hold=1001", "q: 'hold=1001': " HOLD_MSG);
    expect_error("q:hold=1.5", "q: 'hold=1.5': " HOLD_MSG);
    expect_error("q:hold=", "q: 'hold=': " HOLD_MSG);
    expect_error("q:hold=5:hold=6", "q: 'hold=6' is given twice (or a second heuristic set)");
    expect_error("q:circlng",
                 "q: 'circlng' is not actions, advise, alone, alpha=A, gamma=G, epsilon=E, q0=X, decay=mul|sub, hold=S "
                 "or a heuristic set (9, 8, 5 or a comma list of names) (did you mean the heuristic 'circling'?)");
}

/* dqn and dqn:actions: q's options that are no Q table's, Table 5.2's ε
 * schedule, teams and holds as q's; the Q table's options and advising
 * refused with a message naming the problem; written back and parsed again
 * to the same fields. */
static void test_dqn_takes_qs_options_but_not_the_tables(void **state)
{
    (void)state;
    robot_config_t cfg, again;
    char why[WHY_CAP];
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_int_equal(parse("dqn", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_DQN);
    assert_int_equal(cfg.set.count, bhv_set_table_7_2().count);
    assert_true(cfg.q.teaming);
    assert_true(controller_spec_format(&cfg, text, sizeof text));
    assert_string_equal(text, "dqn:8:epsilon=0.5");
    assert_int_equal(parse("dqn:5:alone:hold=60:epsilon=0.25:decay=sub", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_DQN);
    assert_false(cfg.q.teaming);
    assert_int_equal(cfg.q.hold_max_ms, 60000);
    assert_true(controller_spec_format(&cfg, text, sizeof text));
    assert_int_equal(parse(text, &again, why), CONTROLLER_SPEC_OK);
    assert_int_equal(again.controller, ROBOT_CTRL_DQN);
    assert_int_equal(again.q.hold_max_ms, 60000);
    assert_false(again.q.teaming);
    assert_true(again.q.table.epsilon0 == 0.25f);
    assert_int_equal(again.q.table.decay, HH_QTABLE_DECAY_SUBTRACTIVE);
    assert_int_equal(parse("dqn:actions:epsilon=0.3", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_DQN_ACTIONS);
    assert_true(controller_spec_format(&cfg, text, sizeof text));
    assert_string_equal(text, "dqn:actions:epsilon=0.3");
    expect_error("dqn:advise", "dqn: advise is importance advising over a Q table (§5.3); the DQN controllers have none");
    expect_error("dqn:alpha=0.1", "dqn: alpha is the Q table's learning rate; the trainer's is Adam's (Table 6.1, tools/train)");
    expect_error("dqn:gamma=0.9", "dqn: gamma is the Q table's discount; the trainer's is Table 6.1's 0.99 (tools/train)");
    expect_error("dqn:q0=3", "dqn: q0 is the Q table's initial value; a DQN robot has no table");
    expect_error("dqn:actions:hold=5", "dqn (its options are q's): q:actions: hold keeps an engaged heuristic (a bridging "
                                       "line); the learner over actions runs no heuristic to hold");
    expect_error("dqn:epsilon=2", "dqn (its options are q's): q: 'epsilon=2': epsilon (the initial exploration factor) "
                                  "must be a number in [0, 1]");
}

/* q:actions: Table 5.2 over the action bins; the set stays the caller's,
 * no teams, no advice; the learner's options in any order and back. */
static void test_q_actions_is_table_5_2_over_the_action_bins(void **state)
{
    (void)state;
    robot_config_t cfg, again;
    char why[WHY_CAP];
    assert_int_equal(parse("q:actions", &cfg, why), CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_Q_ACTIONS);
    const bhv_set_t callers = robot_default_config().set;
    assert_int_equal(cfg.set.count, callers.count);
    assert_memory_equal(cfg.set.ids, callers.ids, callers.count * sizeof callers.ids[0]);
    assert_false(cfg.q.teaming);
    assert_false(cfg.q.advising);
    assert_true(cfg.q.table.alpha == 0.01f && cfg.q.table.gamma == 0.7f && cfg.q.table.epsilon0 == 0.5f);
    assert_int_equal(cfg.reward.interval_ms, 40000); /* the caller's: the run sets 1 s (§5.5.1) */
    expect_format(&cfg, "q:actions:alpha=0.01:gamma=0.7:epsilon=0.5");

    assert_int_equal(parse("q:epsilon=0.2:actions:q0=1.5:alpha=0.1:decay=sub:reward=gps", &cfg, why),
                     CONTROLLER_SPEC_OK);
    assert_int_equal(cfg.controller, ROBOT_CTRL_Q_ACTIONS);
    assert_true(cfg.q.table.alpha == 0.1f && cfg.q.table.epsilon0 == 0.2f && cfg.q.table.q_initial == 1.5f);
    assert_int_equal(cfg.q.table.decay, HH_QTABLE_DECAY_SUBTRACTIVE);
    const char *canon = "q:actions:alpha=0.1:gamma=0.7:epsilon=0.2:q0=1.5:decay=sub:reward=gps";
    expect_format(&cfg, canon);
    assert_int_equal(parse(canon, &again, why), CONTROLLER_SPEC_OK);
    assert_same_spec_fields(&cfg, &again);
    /* Advising cannot run over actions: no spec for it. */
    cfg.q.advising = true;
    char text[CONTROLLER_SPEC_TEXT_MAX];
    assert_false(controller_spec_format(&cfg, text, sizeof text));
}

/* What does not apply to actions is refused, saying why; the action
 * primitive is no heuristic for fixed:, a set or a one-name set. */
static void test_q_actions_refuses_what_does_not_apply_and_the_primitive_is_no_heuristic(void **state)
{
    (void)state;
    expect_error("q:actions:advise", "q:actions: advise is importance advising over heuristics (§5.3); the learner "
                                     "over actions (Alg. 10) has none");
    expect_error("q:alone:actions", "q:actions: alone is implied: the learner over actions has no teams (teams "
                                    "form over cooperative heuristics, §5.2)");
    const char *set_msg = "q:actions: a heuristic set is given, but the learner over actions chooses among the "
                          "action bins of Eq. 5.2 (firmware/behaviours/action.h), not heuristics";
    expect_error("q:actions:8", set_msg);
    expect_error("q:exploring,circling:actions", set_msg);
    expect_error("q:actions:actions", "q: 'actions' is given twice (or a second heuristic set)");
    expect_error("q:actions:hold=10", "q:actions: hold keeps an engaged heuristic (a bridging line); the learner over "
                                      "actions runs no heuristic to hold");
    expect_error("q:actions:gamma=1", "q: 'gamma=1': gamma (the discount factor) must be a number in [0, 1)");
#define PRIMITIVE "'action' is no heuristic: it runs the action a q:actions controller chooses (use q:actions)"
    expect_error("fixed:action", "fixed: " PRIMITIVE);
    expect_error("random:exploring,action",
                 "'exploring,action' is not a heuristic set (9, 8, 5 or a comma list of names): " PRIMITIVE);
    expect_error("random:action", "'action' is not a heuristic set (9, 8, 5 or a comma list of names): " PRIMITIVE);
    expect_error("q:action", "q: 'action' is not actions, advise, alone, alpha=A, gamma=G, epsilon=E, q0=X, "
                             "decay=mul|sub, hold=S or a heuristic set (9, 8, 5 or a comma list of names): " PRIMITIVE);
    expect_error("mab:action", "mab: 'action' is not a selection (sr, gr, rw), a decision (vote, maxsum, maxmin), "
                               "a heuristic set (9, 8, 5 or a comma list of names), gamma=G, h0=X, rounds=N, "
                               "ucb=ran|all, readings=v1|v2|v3 or share: " PRIMITIVE);
#undef PRIMITIVE
    /* No spec for a fixed primitive or a set holding it. */
    robot_config_t cfg = robot_default_config();
    char text[CONTROLLER_SPEC_TEXT_MAX];
    cfg.controller = ROBOT_CTRL_FIXED;
    cfg.heuristic = BHV_ACTION;
    assert_false(controller_spec_format(&cfg, text, sizeof text));
    cfg.controller = ROBOT_CTRL_RANDOM;
    cfg.set.ids[0] = BHV_ACTION;
    assert_false(controller_spec_format(&cfg, text, sizeof text));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fixed_name_runs_that_heuristic),
        cmocka_unit_test(test_every_controller_takes_a_trailing_reward_reading),
        cmocka_unit_test(test_q_alone_is_table_5_2_over_table_7_2_with_teams),
        cmocka_unit_test(test_q_options_in_any_order_and_back),
        cmocka_unit_test(test_q_errors_name_the_option),
        cmocka_unit_test(test_random_defaults_to_table_7_1_and_takes_a_set),
        cmocka_unit_test(test_mab_alone_is_rw_vote_nine_with_the_callers_gamma_and_ucb),
        cmocka_unit_test(test_mab_options_in_any_order),
        cmocka_unit_test(test_none_runs_no_firmware_and_leaves_the_config),
        cmocka_unit_test(test_every_error_has_the_simulators_text),
        cmocka_unit_test(test_an_unknown_name_is_answered_with_the_closest_and_every_name),
        cmocka_unit_test(test_a_long_unknown_name_is_quoted_cut_and_the_message_fits),
        cmocka_unit_test(test_a_long_message_is_cut_to_the_buffer_and_terminated),
        cmocka_unit_test(test_spec_length_plus_extra_holds_any_message),
        cmocka_unit_test(test_gamma_is_the_float_strtof_gives),
        cmocka_unit_test(test_format_writes_the_canonical_spec),
        cmocka_unit_test(test_parse_of_format_gives_back_the_controller),
        cmocka_unit_test(test_readings_select_the_bundle_and_ucb_applies_over_it),
        cmocka_unit_test(test_format_refuses_what_has_no_spec),
        cmocka_unit_test(test_the_longest_spec_fits_text_max),
        cmocka_unit_test(test_rounds_sets_votings_cap_within_its_limits),
        cmocka_unit_test(test_h0_sets_every_initial_score_over_the_bundle),
        cmocka_unit_test(test_the_longest_voting_spec_with_rounds_fits_text_max),
        cmocka_unit_test(test_q_actions_is_table_5_2_over_the_action_bins),
        cmocka_unit_test(test_dqn_takes_qs_options_but_not_the_tables),
        cmocka_unit_test(test_q_actions_refuses_what_does_not_apply_and_the_primitive_is_no_heuristic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
