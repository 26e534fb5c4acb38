"""Statistics of the thesis's experiments: mean, sd and the Student-t 95 %
confidence interval across seeds; the two-sided Mann-Whitney U test
(scipy.stats.mannwhitneyu); the learning-improvement curve e(t) of §4.5.3."""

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
        return significance_mark(self.p)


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
