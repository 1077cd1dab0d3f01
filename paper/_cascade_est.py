"""The accumulation point of the proven period-doubling cascade, extrapolated (NOT proven), shared by
make_report.py and plot_extra.py (check_report.py re-derives it with its own code).

Geometric tail from the last proven level N: phi_inf = phi_N + d_N / (delta - 1), d_N = phi_N - phi_{N-1}
(interval midpoints), with delta the midpoint of the last proven ratio for the estimate and, for the
band, every delta in the hull of the last two proven ratio enclosures (the assumption: the ratios of
the levels beyond N stay in that range)."""


def hexf(s):
    s = str(s)
    return float.fromhex(s) if "0x" in s else float(s)


def phi_inf_estimate(cert):
    """(estimate, band_lo, band_hi, delta_lo, delta_hi) from a cascade certificate, or None."""
    if not cert:
        return None
    lv = [x for x in cert.get("levels", []) if x.get("proven")]
    ds = cert.get("deltas", [])
    if len(lv) < 3 or len(ds) < 2:
        return None
    mid = lambda x: 0.5 * (hexf(x["phi"][0]) + hexf(x["phi"][1]))  # noqa: E731
    dN = mid(lv[-1]) - mid(lv[-2])
    dlo = min(hexf(x["delta"][0]) for x in ds[-2:])
    dhi = max(hexf(x["delta"][1]) for x in ds[-2:])
    dmid = 0.5 * (hexf(ds[-1]["delta"][0]) + hexf(ds[-1]["delta"][1]))
    est = mid(lv[-1]) + dN / (dmid - 1)
    band = sorted([mid(lv[-1]) + dN / (dlo - 1), mid(lv[-1]) + dN / (dhi - 1)])
    return est, band[0], band[1], dlo, dhi
