/* Tests for firmware/hh/hh_team.c: the handshake makes both sides members;
 * only members' shares are averaged (Alg. 11 line 13, by hand); leaving
 * (LEAVE, another heuristic, silence) removes a member; old shares are not
 * averaged; and N instances over a medium that loses, duplicates and
 * delays messages form their teams and average their rewards. Built
 * against firmware/hh alone (the domain barrier). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "hh_team.h"
#include "rng_for_tests.h"

#define H_BRIDGE 3u   /* a cooperative heuristic's index */
#define H_SWEEP 5u    /* another */
#define H_EXPLORE 1u  /* not cooperative */

static hh_team_msg_t pop_one(hh_team_t *t)
{
    hh_team_msg_t m;
    assert_true(hh_team_pop(t, &m));
    return m;
}

static void test_default_config_waits_one_iteration_and_forgets_after_three(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    assert_int_equal(c.recall_ms, 1000);
    assert_int_equal(c.member_timeout_ms, 3000);
    assert_int_equal(c.share_max_age_ms, 1000);
}

static void test_a_cooperative_choice_calls_and_a_plain_one_does_not(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t t;
    hh_team_init(&t, &c, 7u);
    hh_team_set(&t, H_EXPLORE, false, 0u);
    hh_team_msg_t m;
    assert_false(hh_team_pop(&t, &m));
    hh_team_set(&t, H_BRIDGE, true, 10u);
    m = pop_one(&t);
    assert_int_equal(m.kind, HH_TEAM_CALL);
    assert_int_equal(m.from, 7);
    assert_int_equal(m.to, HH_TEAM_TO_ALL);
    assert_int_equal(m.heuristic, H_BRIDGE);
    hh_team_set(&t, H_BRIDGE, true, 20u); /* the same: nothing */
    assert_false(hh_team_pop(&t, &m));
}

static void test_the_handshake_makes_both_robots_members(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t a, b;
    hh_team_init(&a, &c, 1u);
    hh_team_init(&b, &c, 2u);
    hh_team_set(&b, H_BRIDGE, true, 0u);
    (void)pop_one(&b); /* b's CALL, heard by nobody */
    hh_team_set(&a, H_BRIDGE, true, 100u);
    const hh_team_msg_t call = pop_one(&a);
    hh_team_receive(&b, &call, 110u);
    assert_int_equal(hh_team_size(&b), 1);
    const hh_team_msg_t join = pop_one(&b);
    assert_int_equal(join.kind, HH_TEAM_JOIN);
    assert_int_equal(join.to, 1);
    assert_int_equal(hh_team_size(&a), 0);
    hh_team_receive(&a, &join, 120u);
    assert_int_equal(hh_team_size(&a), 1);
    assert_int_equal(a.members[0].id, 2);
    assert_int_equal(b.members[0].id, 1);
}

static void test_a_call_for_another_heuristic_or_a_join_for_another_robot_is_no_handshake(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t a;
    hh_team_init(&a, &c, 1u);
    hh_team_set(&a, H_BRIDGE, true, 0u);
    (void)pop_one(&a);
    const hh_team_msg_t other = { .kind = HH_TEAM_CALL, .from = 4u, .to = HH_TEAM_TO_ALL, .heuristic = H_SWEEP };
    hh_team_receive(&a, &other, 5u);
    const hh_team_msg_t join_c = { .kind = HH_TEAM_JOIN, .from = 5u, .to = 9u, .heuristic = H_BRIDGE };
    hh_team_receive(&a, &join_c, 6u);
    const hh_team_msg_t share = { .kind = HH_TEAM_SHARE, .from = 6u, .to = HH_TEAM_TO_ALL, .heuristic = H_BRIDGE,
                                  .reward = 9.0f };
    hh_team_receive(&a, &share, 7u);
    assert_int_equal(hh_team_size(&a), 0);
    hh_team_msg_t m;
    assert_false(hh_team_pop(&a, &m));
    /* Not cooperative now: a CALL is not answered. */
    hh_team_t b;
    hh_team_init(&b, &c, 2u);
    hh_team_set(&b, H_EXPLORE, false, 0u);
    const hh_team_msg_t call = { .kind = HH_TEAM_CALL, .from = 1u, .to = HH_TEAM_TO_ALL, .heuristic = H_EXPLORE };
    hh_team_receive(&b, &call, 1u);
    assert_false(hh_team_pop(&b, &m));
    assert_int_equal(hh_team_size(&b), 0);
}

/* a with members 2 and 3 (by handshake), at time 0. */
static void team_of_three(hh_team_t *a, const hh_team_config_t *c)
{
    hh_team_init(a, c, 1u);
    hh_team_set(a, H_BRIDGE, true, 0u);
    (void)pop_one(a);
    for (uint16_t id = 2u; id <= 3u; ++id) {
        const hh_team_msg_t join = { .kind = HH_TEAM_JOIN, .from = id, .to = 1u, .heuristic = H_BRIDGE };
        hh_team_receive(a, &join, 0u);
    }
    assert_int_equal(hh_team_size(a), 2);
}

static void test_the_average_is_alg_11_line_13_over_members_shares(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t a;
    team_of_three(&a, &c);
    uint8_t n = 99u;
    assert_true(hh_team_average(&a, 6.0f, 500u, &n) == 6.0f); /* no share yet: r_u (line 16) */
    assert_int_equal(n, 0);
    const hh_team_msg_t s2 = { .kind = HH_TEAM_SHARE, .from = 2u, .to = HH_TEAM_TO_ALL, .heuristic = H_BRIDGE,
                               .reward = 10.0f };
    const hh_team_msg_t s3 = { .kind = HH_TEAM_SHARE, .from = 3u, .to = HH_TEAM_TO_ALL, .heuristic = H_BRIDGE,
                               .reward = 2.0f };
    hh_team_receive(&a, &s2, 900u);
    assert_true(fabsf(hh_team_average(&a, 6.0f, 1000u, &n) - 8.0f) < 1e-6f); /* (6 + 10) / 2 */
    assert_int_equal(n, 1);
    hh_team_receive(&a, &s3, 950u);
    hh_team_receive(&a, &s3, 960u); /* a duplicate changes nothing */
    assert_true(fabsf(hh_team_average(&a, 6.0f, 1000u, &n) - 6.0f) < 1e-6f); /* (6 + 10 + 2) / 3 */
    assert_int_equal(n, 2);
    /* More than share_max_age_ms later both are stale. */
    assert_true(hh_team_average(&a, 6.0f, 960u + 1001u, &n) == 6.0f);
    assert_int_equal(n, 0);
    /* Sharing sends our reward. */
    assert_true(hh_team_share(&a, 6.0f, 1000u));
    const hh_team_msg_t out = pop_one(&a);
    assert_int_equal(out.kind, HH_TEAM_SHARE);
    assert_true(out.reward == 6.0f);
}

static void test_leave_another_heuristic_and_silence_remove_a_member(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t a;
    team_of_three(&a, &c);
    const hh_team_msg_t leave = { .kind = HH_TEAM_LEAVE, .from = 2u, .to = HH_TEAM_TO_ALL, .heuristic = H_BRIDGE };
    hh_team_receive(&a, &leave, 100u);
    assert_int_equal(hh_team_size(&a), 1);
    assert_int_equal(a.members[0].id, 3);
    /* 3 is heard calling for another heuristic: its LEAVE was lost. */
    const hh_team_msg_t moved = { .kind = HH_TEAM_CALL, .from = 3u, .to = HH_TEAM_TO_ALL, .heuristic = H_SWEEP };
    hh_team_receive(&a, &moved, 200u);
    assert_int_equal(hh_team_size(&a), 0);
    assert_int_equal(a.counters.left, 2);
    /* Silence: a member heard at 0 is gone after member_timeout_ms. */
    team_of_three(&a, &c);
    hh_team_tick(&a, c.member_timeout_ms);
    assert_int_equal(hh_team_size(&a), 2);
    hh_team_tick(&a, c.member_timeout_ms + 1u);
    assert_int_equal(hh_team_size(&a), 0);
    assert_int_equal(a.counters.expired, 2);
}

static void test_choosing_another_heuristic_leaves_the_team(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t a;
    team_of_three(&a, &c);
    hh_team_msg_t m;
    while (hh_team_pop(&a, &m)) {
    }
    hh_team_set(&a, H_EXPLORE, false, 50u);
    m = pop_one(&a);
    assert_int_equal(m.kind, HH_TEAM_LEAVE);
    assert_int_equal(m.heuristic, H_BRIDGE);
    assert_false(hh_team_pop(&a, &m)); /* not cooperative: no CALL */
    assert_int_equal(hh_team_size(&a), 0);
    assert_false(hh_team_share(&a, 1.0f, 60u));
}

static void test_the_call_is_repeated_while_alone_and_less_often_in_a_team(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t a;
    hh_team_init(&a, &c, 1u);
    hh_team_set(&a, H_BRIDGE, true, 0u);
    (void)pop_one(&a);
    hh_team_msg_t m;
    hh_team_tick(&a, c.recall_ms - 1u);
    assert_false(hh_team_pop(&a, &m));
    hh_team_tick(&a, c.recall_ms);
    assert_int_equal(pop_one(&a).kind, HH_TEAM_CALL);
    const hh_team_msg_t join = { .kind = HH_TEAM_JOIN, .from = 2u, .to = 1u, .heuristic = H_BRIDGE };
    hh_team_receive(&a, &join, c.recall_ms + 1u);
    hh_team_tick(&a, 2u * c.recall_ms + 1u);
    assert_false(hh_team_pop(&a, &m)); /* teamed: not yet */
    /* A CALL from a member is answered again (repairs a JOIN lost the other way). */
    const hh_team_msg_t call = { .kind = HH_TEAM_CALL, .from = 2u, .to = HH_TEAM_TO_ALL, .heuristic = H_BRIDGE };
    hh_team_receive(&a, &call, 2u * c.recall_ms + 2u);
    m = pop_one(&a);
    assert_int_equal(m.kind, HH_TEAM_JOIN);
    assert_int_equal(m.to, 2);
}

static void test_a_full_outbox_drops_and_counts(void **state)
{
    (void)state;
    const hh_team_config_t c = hh_team_default_config();
    hh_team_t a;
    hh_team_init(&a, &c, 1u);
    hh_team_set(&a, H_BRIDGE, true, 0u);
    for (uint16_t id = 2u; id < 2u + HH_TEAM_OUTBOX_MAX + 2u; ++id) {
        const hh_team_msg_t call = { .kind = HH_TEAM_CALL, .from = id, .to = HH_TEAM_TO_ALL, .heuristic = H_BRIDGE };
        hh_team_receive(&a, &call, 1u);
    }
    assert_int_equal(a.out_count, HH_TEAM_OUTBOX_MAX);
    assert_int_equal(a.counters.dropped, 3); /* the CALL took one place, then 4 + 2 JOINs for 3 places */
}

/* ---- N robots over a faulty medium -------------------------------------- */

#define NET_ROBOTS 6u
#define NET_QUEUE 256u
#define NET_TICK_MS 50u

typedef struct net_msg {
    hh_team_msg_t m;
    uint32_t deliver_ms;
    uint8_t to_robot;
} net_msg_t;

typedef struct net {
    hh_team_t robots[NET_ROBOTS];
    net_msg_t queue[NET_QUEUE];
    unsigned count;
    uint32_t rng;
    double loss, dup;
    uint32_t max_delay_ms;
} net_t;

/* Everything robots queued goes to every other robot, each copy lost with
 * probability loss, duplicated with dup, delayed up to max_delay_ms. */
static void net_send(net_t *n, uint32_t now_ms)
{
    for (uint8_t r = 0; r < NET_ROBOTS; ++r) {
        hh_team_msg_t m;
        while (hh_team_pop(&n->robots[r], &m)) {
            for (uint8_t to = 0; to < NET_ROBOTS; ++to) {
                if (to == r) {
                    continue;
                }
                const int copies = unit01(&n->rng) < n->loss ? 0 : (unit01(&n->rng) < n->dup ? 2 : 1);
                for (int k = 0; k < copies; ++k) {
                    assert_true(n->count < NET_QUEUE);
                    const uint32_t delay = n->max_delay_ms > 0u ? xorshift32(&n->rng) % (n->max_delay_ms + 1u) : 0u;
                    n->queue[n->count++] = (net_msg_t){ .m = m, .deliver_ms = now_ms + delay, .to_robot = to };
                }
            }
        }
    }
}

static void net_deliver(net_t *n, uint32_t now_ms)
{
    unsigned keep = 0u;
    for (unsigned i = 0; i < n->count; ++i) {
        if (n->queue[i].deliver_ms <= now_ms) {
            hh_team_receive(&n->robots[n->queue[i].to_robot], &n->queue[i].m, now_ms);
        } else {
            n->queue[keep++] = n->queue[i];
        }
    }
    n->count = keep;
}

/* Robots 0-3 run the cooperative H_BRIDGE, 4-5 H_SWEEP, for `seconds`
 * iterations of 1 s: each shares r_u = its index + 1 at the iteration's end
 * and averages 150 ms later. Returns the mean over robots and iterations
 * (after the first 5) of |r_a − the true average of its group|. */
static double run_net(net_t *n, unsigned seconds, unsigned *averaged_with_all)
{
    const hh_team_config_t c = hh_team_default_config();
    for (uint8_t r = 0; r < NET_ROBOTS; ++r) {
        hh_team_init(&n->robots[r], &c, (uint16_t)(r + 1u));
        hh_team_set(&n->robots[r], r < 4u ? H_BRIDGE : H_SWEEP, true, (uint32_t)r * 7u);
    }
    double err = 0.0;
    unsigned samples = 0u;
    *averaged_with_all = 0u;
    for (uint32_t now = 0u; now < seconds * 1000u; now += NET_TICK_MS) {
        net_deliver(n, now);
        for (uint8_t r = 0; r < NET_ROBOTS; ++r) {
            hh_team_tick(&n->robots[r], now);
            if (now % 1000u == 0u && now > 0u) {
                (void)hh_team_share(&n->robots[r], (float)(r + 1u), now);
            }
            if (now % 1000u == 150u && now > 1000u * 5u) {
                uint8_t got = 0u;
                const float ra = hh_team_average(&n->robots[r], (float)(r + 1u), now, &got);
                const double truth = r < 4u ? (1.0 + 2.0 + 3.0 + 4.0) / 4.0 : (5.0 + 6.0) / 2.0;
                err += fabs((double)ra - truth);
                samples++;
                *averaged_with_all += got == (r < 4u ? 3u : 1u) ? 1u : 0u;
            }
        }
        net_send(n, now);
    }
    return err / (double)samples;
}

static void test_six_robots_on_a_perfect_medium_average_exactly_their_groups(void **state)
{
    (void)state;
    static net_t n;
    memset(&n, 0, sizeof n);
    n.rng = 12345u;
    unsigned all = 0u;
    const double err = run_net(&n, 30u, &all);
    assert_true(err < 1e-6);
    assert_int_equal(all, 6u * 25u); /* iterations 6..30, averaged at x.150 s */
    for (uint8_t r = 0; r < NET_ROBOTS; ++r) {
        assert_int_equal(hh_team_size(&n.robots[r]), r < 4u ? 3 : 1);
    }
}

static void test_loss_duplication_and_delay_only_thin_the_average(void **state)
{
    (void)state;
    static net_t n;
    memset(&n, 0, sizeof n);
    n.rng = 777u;
    n.loss = 0.2;
    n.dup = 0.2;
    n.max_delay_ms = 100u; /* within the 150 ms wait */
    unsigned all = 0u;
    const double err = run_net(&n, 200u, &all);
    /* Every robot's team forms despite 20 % loss (the CALL is repeated),
     * and an average misses a member only when its share was lost: with
     * loss 0.2 the chance that all 3 (bridging) or 1 (sweeping) shares
     * arrive is 0.8^3 = 0.51 or 0.8, so well over a third of the averages
     * are over the whole group. The error of an average with members
     * missing is bounded by the group's spread (1.5 for 1..4). */
    assert_true(all > 6u * 194u / 3u);
    assert_true(err < 1.0);
    unsigned members = 0u;
    for (uint8_t r = 0; r < NET_ROBOTS; ++r) {
        members += hh_team_size(&n.robots[r]);
    }
    assert_true(members >= 12u); /* 3·4 + 1·2 = 14 at most; at most one dropped by a run of lost shares */
}

static void test_a_robot_that_leaves_mid_team_stops_counting_for_the_others(void **state)
{
    (void)state;
    static net_t n;
    memset(&n, 0, sizeof n);
    n.rng = 99u;
    unsigned all = 0u;
    (void)run_net(&n, 10u, &all);
    assert_int_equal(hh_team_size(&n.robots[0]), 3);
    /* Robot 4 (id 4, bridging) switches to a plain heuristic. */
    hh_team_set(&n.robots[3], H_EXPLORE, false, 10000u);
    net_send(&n, 10000u);
    net_deliver(&n, 10000u);
    for (uint8_t r = 0; r < 3u; ++r) {
        assert_int_equal(hh_team_size(&n.robots[r]), 2);
        for (uint8_t i = 0; i < hh_team_size(&n.robots[r]); ++i) {
            assert_int_not_equal(n.robots[r].members[i].id, 4);
        }
    }
    /* Even if its LEAVE is lost, silence removes it (below), and its old
     * share is not averaged after share_max_age_ms. */
    static net_t m;
    memset(&m, 0, sizeof m);
    m.rng = 99u;
    (void)run_net(&m, 10u, &all);
    hh_team_set(&m.robots[3], H_EXPLORE, false, 10000u);
    hh_team_msg_t drop;
    while (hh_team_pop(&m.robots[3], &drop)) {
    }
    const hh_team_config_t c = hh_team_default_config();
    hh_team_tick(&m.robots[0], 10000u + c.member_timeout_ms + 1u);
    assert_int_equal(hh_team_size(&m.robots[0]), 0); /* nothing delivered since 10 s: all expire */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_config_waits_one_iteration_and_forgets_after_three),
        cmocka_unit_test(test_a_cooperative_choice_calls_and_a_plain_one_does_not),
        cmocka_unit_test(test_the_handshake_makes_both_robots_members),
        cmocka_unit_test(test_a_call_for_another_heuristic_or_a_join_for_another_robot_is_no_handshake),
        cmocka_unit_test(test_the_average_is_alg_11_line_13_over_members_shares),
        cmocka_unit_test(test_leave_another_heuristic_and_silence_remove_a_member),
        cmocka_unit_test(test_choosing_another_heuristic_leaves_the_team),
        cmocka_unit_test(test_the_call_is_repeated_while_alone_and_less_often_in_a_team),
        cmocka_unit_test(test_a_full_outbox_drops_and_counts),
        cmocka_unit_test(test_six_robots_on_a_perfect_medium_average_exactly_their_groups),
        cmocka_unit_test(test_loss_duplication_and_delay_only_thin_the_average),
        cmocka_unit_test(test_a_robot_that_leaves_mid_team_stops_counting_for_the_others),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
