"""Observed order and GCI (Celik et al. 2008) on series with a known order."""
import math

import pytest

from sph.analysis.convergence import consecutive_orders, observed_order


@pytest.mark.parametrize("order", [1.0, 2.0, 1.5])
def test_recovers_the_order_with_unequal_ratios(order):
    h = [0.02, 0.01, 0.0075]          # the workflow's series: r = 2 and 4/3
    exact = 0.0234
    phi = [exact * (1 - 3.0 * x ** order) for x in h]
    r = observed_order(h, phi)
    assert r["p"] == pytest.approx(order, rel=1e-6)
    assert r["phi_ext"] == pytest.approx(exact, rel=1e-9)
    assert r["kind"] == "monotone"
    # the GCI of the finest bounds its true relative error (factor of safety 1.25)
    true = abs(phi[2] - exact) / abs(phi[2])
    assert true < r["gci_fine"] < 1.3 * true


def test_oscillatory_and_diverging_series_are_flagged():
    assert observed_order([0.02, 0.01, 0.005], [1.0, 1.1, 1.05])["kind"] == "oscillatory"
    assert observed_order([0.02, 0.01, 0.005], [1.0, 1.01, 1.05])["kind"] == "diverging"
    assert math.isnan(observed_order([0.02, 0.01, 0.005], [1.0, 1.0, 1.1])["p"])


def test_a_converging_series_with_the_larger_ratio_fine_is_not_flagged_diverging():
    """dp = 0.02, 0.015, 0.0075 m (r21 = 2, r32 = 4/3): a first-order error changes more
    between the two finer runs than between the two coarser ones, and still converges;
    a change past ln r21 / ln r32 times the coarser one has no positive order."""
    h = [0.02, 0.015, 0.0075]
    r = observed_order(h, [0.01 + 0.5 * x for x in h])
    assert r["kind"] == "monotone"
    assert r["p"] == pytest.approx(1.0, rel=1e-6)
    assert r["phi_ext"] == pytest.approx(0.01, rel=1e-9)
    bound = math.log(2.0) / math.log(4.0 / 3.0)
    e32 = 0.001
    assert observed_order(h, [1.0, 1.0 + e32, 1.0 + e32 * (1 + 1.05 * bound)])["kind"] == "diverging"
    assert observed_order(h, [1.0, 1.0 + e32, 1.0 + e32 * (1 + 0.95 * bound)])["kind"] == "monotone"


def test_consecutive_orders_put_the_finest_three_first():
    """A second-order series with a fourth-order term that only the coarse levels feel:
    the finest three read p close to 2 and extrapolate to the limit; the coarsest three
    read another order and miss it."""
    h = [0.02, 0.015, 0.01, 0.0075]
    phi = [1.0 + 2.0 * x ** 2 + 2.0e3 * x ** 4 for x in h]
    rows = consecutive_orders(h, phi)
    assert [r["h_fine"] for r in rows] == [0.0075, 0.01]
    assert abs(rows[0]["p"] - 2.0) < abs(rows[1]["p"] - 2.0)
    assert abs(rows[0]["phi_ext"] - 1.0) < 0.5 * abs(rows[1]["phi_ext"] - 1.0)
    exact = consecutive_orders(h, [1.0 + 2.0 * x ** 2 for x in h])
    for r in exact:
        assert r["p"] == pytest.approx(2.0, rel=1e-6)
        assert r["phi_ext"] == pytest.approx(1.0, rel=1e-9)
    with pytest.raises(ValueError, match="three or more"):
        consecutive_orders(h[:2], phi[:2])
