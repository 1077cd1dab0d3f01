#!/usr/bin/env python3
"""Fig. 9: orbit diagram of the IP map over phi, from fig09_bifurcation.csv only.
Usage: plot_fig09.py [fig09_bifurcation.csv] [fig09.png]
Black dots: the last kept iterates w (attractor); shaded: chaotic (orange) and freezing (red)
parameter values as computed (period -1 = freeze; chaotic = no period, Lyapunov > 0); lower
panel: Lyapunov exponent (mean log|f'|); inset: the period-doubling cascade."""
import sys
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from _dynamics_csv import read, num, runs

src = sys.argv[1] if len(sys.argv) > 1 else 'fig09_bifurcation.csv'
out = sys.argv[2] if len(sys.argv) > 2 else 'fig09.png'
P, rows = read(src)
axis = P.get('axis', 'phi')
q = [num(r[axis]) for r in rows]
w = [num(r['w']) for r in rows]
reg = [r['regime'] for r in rows]
per_value = {}
for r in rows:
    per_value[num(r[axis])] = (r['regime'], num(r['lyapunov']), int(r['period']))
qs = sorted(per_value)
step = (qs[-1] - qs[0]) / max(1, len(qs) - 1)

fig, (ax, axl) = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True, gridspec_kw={'height_ratios': [3, 1]})
for name, colour, label in (('freezing', 'red', 'freezing'), ('chaotic', 'orange', 'chaotic')):
    first = True
    for a, b in runs(qs, [per_value[x][0] == name for x in qs]):
        for axx in (ax, axl):
            axx.axvspan(a - step / 2, b + step / 2, color=colour, alpha=0.25 if name == 'freezing' else 0.35,
                        lw=0, label=label if (first and axx is ax) else None)
        first = False
walk = [i for i, g in enumerate(reg) if g != 'freezing']
ax.plot([q[i] for i in walk], [w[i] for i in walk], ',', color='k', alpha=0.8)
ax.plot([], [], 'k.', ms=3, label='attractor (last %s of %s iterates)' % (P.get('keep', '?'), P.get('iterations', '?')))
ax.set_ylabel(r'$\omega_n$ after heel strike (rad s$^{-1}$)')
ax.set_title('Fig. 9: orbit diagram over %s (w0 = %s rad/s, tau_l = %s N m, tau_r = %s N)'
             % (axis, P.get('w0'), P.get('tau_l'), P.get('tau_r')), fontsize=10)
ax.legend(loc='lower left', fontsize=8)
# inset: cascade. It is placed, in data coordinates, over the longest run of phi values whose orbit
# freezes (no attractor points there), so it cannot hide any part of the diagram; its phi range is
# written to <png>.inset.json, and check_report.py verifies that no walking phi lies under it.
fr_runs = sorted(runs(qs, [per_value[x][0] == 'freezing' for x in qs]), key=lambda r: r[0] - r[1])
ax.autoscale_view()
y0, y1 = ax.get_ylim()
if fr_runs and fr_runs[0][1] - fr_runs[0][0] > 0.15 * (qs[-1] - qs[0]):
    a, b = fr_runs[0]
    pad = 0.04 * (b - a)
    box = [a + pad, y0 + 0.45 * (y1 - y0), (b - a) - 2 * pad, 0.52 * (y1 - y0)]
    ins = ax.inset_axes(box, transform=ax.transData)
    ax.set_ylim(y0, y1)
    import json
    json.dump({'phi_from': box[0], 'phi_to': box[0] + box[2], 'w_from': box[1], 'w_to': box[1] + box[3]},
              open(out + '.inset.json', 'w'))
else:  # no long freezing run: the inset goes below the plot instead of over it
    ins = ax.inset_axes([0.43, -0.9, 0.27, 0.40])
sel = [i for i in walk if -2.05 <= q[i] <= -0.6 and w[i] >= -0.6]  # the low-speed band only
ins.plot([q[i] for i in sel], [w[i] for i in sel], ',', color='k')
for a, b in runs(qs, [per_value[x][0] == 'chaotic' for x in qs]):
    if b >= -2.05 and a <= -0.6:
        ins.axvspan(a - step / 2, b + step / 2, color='orange', alpha=0.35, lw=0)
ins.set_xlim(-2.05, -0.6)
ins.set_title('low-speed band: period-doubling cascade and chaos', fontsize=8)
ins.tick_params(labelsize=7)
lq = [x for x in qs if per_value[x][1] == per_value[x][1]]
axl.plot(lq, [per_value[x][1] for x in lq], 'b.', ms=1.5)
axl.axhline(0, color='k', lw=0.6)
axl.set_ylabel("Lyapunov exponent\nmean log|f'|")
axl.set_xlabel(r'$\phi$ (rad)' if axis == 'phi' else axis)
fig.tight_layout()
fig.savefig(out, dpi=150)
print('wrote', out)
