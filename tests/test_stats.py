"""nao_lab.stats: the small statistics the summaries share."""

from __future__ import annotations

import math

from nao_lab.stats import finite_mean


def test_the_finite_mean_skips_what_has_no_value_and_says_none_where_nothing_has():
    assert finite_mean([1.0, math.nan, 3.0, math.inf]) == 2.0
    assert finite_mean([math.nan, math.nan]) is None  # the league server's kick trials: no contacts, no fitness
    assert finite_mean([]) is None
