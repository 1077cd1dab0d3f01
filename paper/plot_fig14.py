#!/usr/bin/env python3
"""Fig. 14: period-3 orbits over the (tau_l, tau_r) plane from fig14_period3.csv only.
Blue: least-period-3 orbits exist (roots of f^3(x) = x on the w grid); green: a stable period-3
orbit (a stable root, or the attractor from w0 has period 3); red: the orbit from w0 freezes;
yellow: attractor of period 1. Usage: plot_fig14.py [fig14_period3.csv] [fig14.png]"""
import sys
import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from matplotlib.colors import ListedColormap
from _dynamics_csv import read, num

src = sys.argv[1] if len(sys.argv) > 1 else 'fig14_period3.csv'
out = sys.argv[2] if len(sys.argv) > 2 else 'fig14.png'
P, rows = read(src)
tl = sorted({num(r['tau_l']) for r in rows})
tr = sorted({num(r['tau_r']) for r in rows})
il = {v: i for i, v in enumerate(tl)}
ir = {v: i for i, v in enumerate(tr)}
# categories: 0 other walking, 1 freezing, 2 period-1 attractor, 3 period-3 orbits exist, 4 stable period 3
Z = np.zeros((len(tr), len(tl)))
for r in rows:
    i, j = ir[num(r['tau_r'])], il[num(r['tau_l'])]
    cat = 0
    if r['regime'] == 'freezing':
        cat = 1
    elif r['attractor_period'] == '1':
        cat = 2
    if int(r['p3_points']) > 0:
        cat = 3
    if int(r['p3_stable']) > 0 or r['attractor_period'] == '3':
        cat = 4
    Z[i, j] = cat
cmap = ListedColormap(['lightgrey', 'salmon', 'khaki', 'royalblue', 'limegreen'])
fig, ax = plt.subplots(figsize=(7, 5.5))
dl = (tl[-1] - tl[0]) / max(1, len(tl) - 1)
dr = (tr[-1] - tr[0]) / max(1, len(tr) - 1)
ax.imshow(Z, origin='lower', aspect='auto', cmap=cmap, vmin=-0.5, vmax=4.5, interpolation='nearest',
          extent=(tl[0] - dl / 2, tl[-1] + dl / 2, tr[0] - dr / 2, tr[-1] + dr / 2))
labels = ['walking, other attractor', 'freezing (from w0)', 'period-1 attractor', 'period-3 orbits exist',
          'stable period-3 orbit']
for k, lab in enumerate(labels):
    ax.plot([], [], 's', color=cmap(k), ms=9, label=lab)
ax.legend(fontsize=8, loc='upper left')
ax.set_xlabel(r'$\tau_l$ (N m)')
ax.set_ylabel(r'$\tau_r$ (N)')
ax.set_title('Fig. 14: period-3 orbits (phi = %s, w0 = %s rad/s, theta_reset = %s)'
             % (P.get('phi'), P.get('w0'), P.get('theta_reset')), fontsize=9)
fig.tight_layout()
fig.savefig(out, dpi=140)
print('wrote', out)
