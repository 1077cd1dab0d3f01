"""Shared code of the walking-and-freezing time-series figures (Figs. 5 and 7): the CSV readers,
the time-series panel (heel strikes, freeze, last steps shaded) and the phase-plane panel. Used by
plot_fig05.py (biped) and plot_fig07.py (IP)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported to the figure scripts)
import numpy as np  # noqa: E402


def read_header(path):
    params = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            if "=" in line:
                k, v = line[1:].split("=", 1)
                params[k.strip()] = v.strip()
    return params


def read_table(path):
    """CSV with '#' comment lines and one header line -> dict of float arrays."""
    rows, names = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            parts = line.strip().split(",")
            if names is None:
                names = parts
            else:
                rows.append([float(x) for x in parts])
    arr = np.array(rows)
    return {n: arr[:, i] for i, n in enumerate(names)}


def read_events(path, n_state):
    """Events CSV (t, kind, n_state values before, n_state after) -> [(t, kind, before, after)]."""
    ev = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("t,"):
                continue
            parts = line.strip().split(",")
            if len(parts) < 2 + 2 * n_state:
                continue
            ev.append((float(parts[0]), parts[1], [float(x) for x in parts[2:2 + n_state]],
                       [float(x) for x in parts[2 + n_state:2 + 2 * n_state]]))
    return ev


def time_series_panel(ax, t, lines, ev, w0, w1, span_label, annotate_steps=False):
    """lines: [(values, plot kwargs)]; heel strikes dotted (annotated with |theta| if asked), the first
    freeze red, the last three steps before it shaded (label span_label)."""
    m = (t >= w0) & (t <= w1)
    for y, kw in lines:
        ax.plot(t[m], y[m], **kw)
    strikes = [e[0] for e in ev if e[1] == "heel_strike"]
    freezes = [e for e in ev if e[1] == "freeze"]
    for i, e in enumerate(e for e in ev if e[1] == "heel_strike" and w0 <= e[0] <= w1):
        ax.axvline(e[0], color="gray", ls=":", lw=0.8, label="heel strike" if i == 0 else None)
        if annotate_steps:
            ax.annotate("%.3f" % abs(e[2][0]), (e[0], e[2][0]), textcoords="offset points", xytext=(2, -10), fontsize=7)
    if freezes:
        tf = freezes[0][0]
        ax.axvline(tf, color="red", lw=1.5, label=f"freeze (t = {tf:.2f} s)")
        before = [s for s in strikes if s < tf]
        start = before[-3] if len(before) >= 3 else w0
        ax.axvspan(start, tf, color="red", alpha=0.08, label=span_label)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlim(w0, w1)
    ax.set_xlabel("time t (s)")


def phase_panel(ax, t, th, om, ev, p0, p1, i_omega, freeze_label, extra=None):
    """(theta, omega) over [p0, p1], the line broken at the resets; heel strikes before/after the
    reset (state index 0 and i_omega of the event states) and the first freeze marked. extra(ax)
    draws more before the legend."""
    freezes = [e for e in ev if e[1] == "freeze"]
    m = (t >= p0) & (t <= p1)
    tt, x, y = t[m], th[m], om[m]
    # break the line at the resets (jumps in theta at equal times)
    jumps = np.where(np.diff(tt) == 0)[0]
    segs = np.split(np.arange(len(tt)), jumps + 1)
    for s in segs:
        ax.plot(x[s], y[s], color="tab:blue", lw=1.2)
    hs = [e for e in ev if e[1] == "heel_strike" and p0 <= e[0] <= p1]
    if hs:
        ax.plot([e[2][0] for e in hs], [e[2][i_omega] for e in hs], "kv", ms=5, label="before heel strike")
        ax.plot([e[3][0] for e in hs], [e[3][i_omega] for e in hs], "k^", ms=5, label="after reset")
    if freezes:
        ax.plot(freezes[0][2][0], freezes[0][2][i_omega], "rx", ms=9, mew=2, label=freeze_label)
    if extra:
        extra(ax)
    ax.set_title("(B) phase plane, %.1f-%.1f s" % (p0, p1))
    ax.legend(fontsize=8)
    ax.tick_params(axis="x", labelrotation=30)


def save(fig, png):
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)
