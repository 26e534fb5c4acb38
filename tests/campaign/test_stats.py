"""Statistics against values computed by hand or by brute force."""

import itertools
import math

import numpy as np
import pytest

from swarmhh_campaign import stats


def brute_force_two_sided_p(x, y):
    """Exact two-sided p of the rank-sum statistic by enumerating every way
    to split the pooled sample: P(|U - mean| >= |u - mean|)."""
    pooled = list(x) + list(y)
    n1 = len(x)

    def u_of(a, b):
        return sum((ai > bj) + 0.5 * (ai == bj) for ai in a for bj in b)

    u = u_of(x, y)
    mean = len(x) * len(y) / 2
    hits = total = 0
    for idx in itertools.combinations(range(len(pooled)), n1):
        a = [pooled[i] for i in idx]
        b = [pooled[i] for i in range(len(pooled)) if i not in idx]
        total += 1
        hits += abs(u_of(a, b) - mean) >= abs(u - mean) - 1e-12
    return u, hits / total


def test_mann_whitney_exact_matches_hand_computed_values():
    # Complete separation, 3 vs 3: U = 0, p = 2 / C(6,3) = 0.1.
    r = stats.mann_whitney([1, 2, 3], [4, 5, 6])
    assert (r.u, r.method) == (0.0, "exact")
    assert r.p == pytest.approx(0.1)
    # 4 vs 4: p = 2 / C(8,4) = 2 / 70.
    r = stats.mann_whitney([5, 6, 7, 8], [1, 2, 3, 4])
    assert r.u == 16.0
    assert r.p == pytest.approx(2 / 70)
    assert r.mark == "‡"
    # Interleaved 3 vs 3: U_x = 3 (3>2, 5>2, 5>4); P(U <= 3) = 7/20, two-sided 0.7.
    r = stats.mann_whitney([1, 3, 5], [2, 4, 6])
    assert r.u == 3.0
    assert r.p == pytest.approx(0.7)
    assert r.mark == "⊖"


def test_mann_whitney_exact_matches_brute_force_enumeration():
    rng = np.random.default_rng(7)
    for n1, n2 in ((4, 5), (6, 6), (3, 7)):
        x = rng.normal(size=n1).round(6)
        y = (rng.normal(size=n2) + 0.8).round(6)
        u, p = brute_force_two_sided_p(x, y)
        r = stats.mann_whitney(x, y)
        assert r.method == "exact"
        assert r.u == pytest.approx(u)
        assert r.p == pytest.approx(p, abs=1e-12)


def test_mann_whitney_with_ties_uses_normal_approximation_computed_by_hand():
    x = [1, 2, 2, 3, 5]
    y = [2, 3, 4, 4, 6, 7]
    n1, n2 = len(x), len(y)
    # U_x by pairs (ties count 1/2): 1:0, 2:0.5, 2:0.5, 3:1.5, 5:4 -> 6.5.
    u = 6.5
    mu = n1 * n2 / 2
    n = n1 + n2
    # Tie groups in the pooled sample: value 2 three times, 3 twice, 4 twice.
    ties = (3**3 - 3) + (2**3 - 2) + (2**3 - 2)
    sigma = math.sqrt(n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1))))
    z = (abs(u - mu) - 0.5) / sigma
    p = math.erfc(z / math.sqrt(2))
    r = stats.mann_whitney(x, y)
    assert r.method == "asymptotic"
    assert r.u == pytest.approx(u)
    assert r.p == pytest.approx(p, rel=1e-9)


def test_mann_whitney_identical_samples_give_p_one_and_empty_gives_none():
    r = stats.mann_whitney([0, 0, 0], [0, 0])
    assert (r.p, r.method) == (1.0, "degenerate")
    assert stats.mann_whitney([], [1, 2]) is None
    assert stats.mann_whitney([float("nan")], [1.0]) is None


def test_summary_mean_sd_and_student_t_interval():
    s = stats.summarize([1, 2, 3, 4])
    assert s.n == 4
    assert s.mean == pytest.approx(2.5)
    assert s.sd == pytest.approx(math.sqrt(5 / 3))          # sample sd, ddof = 1
    # t_{0.975, 3} = 3.182446305...
    assert s.ci_half == pytest.approx(3.182446305284263 * math.sqrt(5 / 3) / 2)
    one = stats.summarize([7.0, float("nan")])
    assert one.n == 1 and one.mean == 7.0 and math.isnan(one.sd)


def test_aggregate_summarizes_each_interval_across_runs():
    m = [[1.0, 10.0], [3.0, float("nan")], [5.0, 14.0]]
    a = stats.aggregate(m)
    assert list(a["n"]) == [3, 2]
    assert a["mean"] == pytest.approx([3.0, 12.0])
    assert a["sd"] == pytest.approx([2.0, math.sqrt(8.0)])


def test_improvement_curve_follows_the_definition_of_section_4_5_3():
    f_l = [2.0, 3.0, 1.0]
    f_nl = [1.0, 1.0, 2.0]
    # e(1) = (2-1)/1; e(2) = (1+2)/(1+1); e(3) = (1+2-1)/(1+1+2)
    assert stats.improvement_curve(f_l, f_nl) == pytest.approx([1.0, 1.5, 0.5])
    e = stats.improvement_curve([1.0, 1.0], [0.0, 2.0])
    assert math.isnan(e[0]) and e[1] == pytest.approx(0.0)


def test_trend_is_the_least_squares_line():
    slope, icpt = stats.trend([1.0, 3.0, 5.0, 7.0])
    assert (slope, icpt) == (pytest.approx(2.0), pytest.approx(-1.0))
