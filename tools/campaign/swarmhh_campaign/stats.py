"""Statistics of the thesis's experiments: mean, sd and the Student-t 95 %
confidence interval across seeds; the two-sided Mann-Whitney U test
(scipy.stats.mannwhitneyu) with Cliff's delta as its effect size and the
Holm-Bonferroni correction over a family of tests; the learning-improvement
curve e(t) of §4.5.3.

Effect size. Cliff's delta, delta = P(X > Y) - P(X < Y) over all pairs of
one run of each condition, computed from the U statistic scipy returns for
the first sample (U1 counts pairs with x > y, ties as 1/2): delta =
2 U1 / (n1 n2) - 1. For two independent samples this is the same number as
the rank-biserial correlation r. It is in [-1, 1]; > 0 when the first
sample (the condition) tends to be larger than the second (its reference).

Holm-Bonferroni. The report tests every cell of a table (environment x
strategy x iteration) against its reference; the m p-values of one table
form one family and are adjusted together (step-down: the i-th smallest p
times (m - i + 1), made monotone, capped at 1), so the marks control the
family-wise error rate at ALPHA per table."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats as sps

CONFIDENCE = 0.95
ALPHA = 0.05              # Table 4.3: ‡ p < 0.05, ⊖ p >= 0.05
MARK_SIGNIFICANT = "‡"
MARK_NOT_SIGNIFICANT = "⊖"
# The exact null distribution of U is used up to this many samples per
# group (scipy's exact method costs ~0.1 s at 30 x 30 and grows fast);
# above it, or with ties, the normal approximation is accurate and exact
# p-values are no longer affordable.
EXACT_MAX_N = 30


@dataclass(frozen=True)
class Summary:
    n: int
    mean: float
    sd: float       # sample standard deviation (ddof = 1)
    ci_half: float  # half-width of the 95 % confidence interval of the mean

    @property
    def ci(self):
        return (self.mean - self.ci_half, self.mean + self.ci_half)


def summarize(values) -> Summary:
    x = np.asarray(values, dtype=float)
    x = x[~np.isnan(x)]
    n = len(x)
    if n == 0:
        return Summary(0, math.nan, math.nan, math.nan)
    mean = float(x.mean())
    if n == 1:
        return Summary(1, mean, math.nan, math.nan)
    sd = float(x.std(ddof=1))
    half = float(sps.t.ppf(0.5 + CONFIDENCE / 2, n - 1) * sd / math.sqrt(n))
    return Summary(n, mean, sd, half)


def aggregate(matrix):
    """Per column (interval) of a runs x intervals array (NaN = no value):
    n, mean, sd and CI half-width, as arrays."""
    m = np.asarray(matrix, dtype=float)
    if m.ndim == 1:
        m = m[None, :]
    cols = [summarize(m[:, j]) for j in range(m.shape[1])]
    return {
        "n": np.array([c.n for c in cols]),
        "mean": np.array([c.mean for c in cols]),
        "sd": np.array([c.sd for c in cols]),
        "ci_half": np.array([c.ci_half for c in cols]),
    }


@dataclass(frozen=True)
class MannWhitney:
    u: float        # U statistic of the first sample
    p: float        # two-sided p-value
    method: str     # "exact", "asymptotic" or "degenerate"
    n1: int
    n2: int

    @property
    def mark(self) -> str:
        """The mark of the raw p (a single test); tables mark Holm-adjusted p."""
        return significance_mark(self.p)

    @property
    def delta(self) -> float:
        """Cliff's delta (= rank-biserial r): 2 U1 / (n1 n2) - 1."""
        return 2.0 * self.u / (self.n1 * self.n2) - 1.0


def holm(pvalues):
    """Holm-Bonferroni adjusted p-values, in the order given; None or NaN
    entries are not tests (not counted in m) and stay as they are."""
    p = [math.nan if v is None else float(v) for v in pvalues]
    idx = [i for i, v in enumerate(p) if not math.isnan(v)]
    m = len(idx)
    out = list(p)
    running = 0.0
    for rank, i in enumerate(sorted(idx, key=lambda j: p[j])):
        running = max(running, min(1.0, (m - rank) * p[i]))  # monotone step-down
        out[i] = running
    return out


def significance_mark(p) -> str:
    if p is None or (isinstance(p, float) and math.isnan(p)):
        return ""
    return MARK_SIGNIFICANT if p < ALPHA else MARK_NOT_SIGNIFICANT


def mann_whitney(x, y) -> MannWhitney | None:
    """Two-sided Mann-Whitney U test of x against y; None when a sample is empty.

    Exact when there are no ties and both samples have at most EXACT_MAX_N
    values; otherwise the normal approximation with tie correction and
    continuity correction. Samples that are all one value give p = 1."""
    a = np.asarray(x, dtype=float)
    b = np.asarray(y, dtype=float)
    a, b = a[~np.isnan(a)], b[~np.isnan(b)]
    if len(a) == 0 or len(b) == 0:
        return None
    pooled = np.concatenate([a, b])
    if np.all(pooled == pooled[0]):
        return MannWhitney(len(a) * len(b) / 2.0, 1.0, "degenerate", len(a), len(b))
    ties = len(np.unique(pooled)) < len(pooled)
    method = "exact" if not ties and max(len(a), len(b)) <= EXACT_MAX_N else "asymptotic"
    r = sps.mannwhitneyu(a, b, alternative="two-sided", method=method, use_continuity=True)
    return MannWhitney(float(r.statistic), float(r.pvalue), method, len(a), len(b))


def min_two_sided_p(n1: int, n2: int) -> float:
    """The smallest two-sided p mann_whitney can give for groups of n1 and
    n2 values without ties: the exact test's 2 / C(n1 + n2, n1) (both
    extreme orderings), or the normal approximation's at U = n1 n2 with
    continuity correction, whichever is smaller."""
    if n1 < 1 or n2 < 1:
        return 1.0
    exact = 2.0 / math.comb(n1 + n2, n1)
    z = (n1 * n2 / 2.0 - 0.5) / math.sqrt(n1 * n2 * (n1 + n2 + 1) / 12.0)
    return min(1.0, exact, math.erfc(z / math.sqrt(2.0)))


def improvement_curve(f_learning, f_no_learning):
    """§4.5.3: e(t) = sum_{i<=t}(f_i^L - f_i^NL) / sum_{i<=t} f_i^NL.

    f_*: per-iteration objective values (area cleaned in interval i). NaN
    where the no-learning sum is still zero."""
    fl = np.asarray(f_learning, dtype=float)
    fn = np.asarray(f_no_learning, dtype=float)
    n = min(len(fl), len(fn))
    num = np.cumsum(fl[:n] - fn[:n])
    den = np.cumsum(fn[:n])
    with np.errstate(divide="ignore", invalid="ignore"):
        e = np.where(den != 0, num / np.where(den != 0, den, 1.0), np.nan)
    return e


def trend(y):
    """Least-squares line through (t, y), t = 1..n: (slope, intercept); the
    'blue line representing the trend' of Fig. 4.16."""
    y = np.asarray(y, dtype=float)
    t = np.arange(1, len(y) + 1, dtype=float)
    ok = ~np.isnan(y)
    if ok.sum() < 2:
        return (math.nan, math.nan)
    slope, intercept = np.polyfit(t[ok], y[ok], 1)
    return (float(slope), float(intercept))
