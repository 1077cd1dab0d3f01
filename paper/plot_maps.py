#!/usr/bin/env python3
"""Figs. 10-12B: f, f^2, f^3 against the diagonal, one panel per family value, from the CSVs
written by fog maps / fig10_12_maps only. Usage: plot_maps.py maps.csv crossings.csv out.png
Black/green/red: f, f^2, f^3; blue: the diagonal w_{n+1} = w_n; red band: the freezing set of f
(f undefined: the first step freezes); pink: f^2 or f^3 undefined; markers: diagonal crossings
(filled = stable |(f^n)'| < 1, open = unstable)."""
import sys
import math
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from _dynamics_csv import read, num, runs

mp, cp, out = (sys.argv[1:4] + [None] * 3)[:3]
mp = mp or 'fig10_maps.csv'
cp = cp or mp.replace('_maps', '_crossings')
out = out or mp.replace('_maps.csv', '.png')
P, rows = read(mp)
_, cross = read(cp)
fam = P.get('family', 'value')
panels = sorted({int(r['panel']) for r in rows})
ncol = 3
nrow = math.ceil(len(panels) / ncol)
fig, axs = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.8 * nrow), squeeze=False)
colours = {1: 'k', 2: 'g', 3: 'r'}
limits = {}
for k, pn in enumerate(panels):
    ax = axs[k // ncol][k % ncol]
    R = [r for r in rows if int(r['panel']) == pn]
    val = R[0][fam]
    ws = sorted({num(r['w']) for r in R})
    step = (ws[-1] - ws[0]) / max(1, len(ws) - 1)
    und1 = {num(r['w']) for r in R if r['n'] == '1' and r['fn'] == ''}
    undn = {num(r['w']) for r in R if r['fn'] == ''}
    for a, b in runs(ws, [x in undn for x in ws]):
        ax.axvspan(a - step / 2, b + step / 2, color='pink', alpha=0.5, lw=0)
    for a, b in runs(ws, [x in und1 for x in ws]):
        ax.axvspan(a - step / 2, b + step / 2, color='red', alpha=0.35, lw=0)
    for n in sorted({int(r['n']) for r in R}):
        xs = [num(r['w']) for r in R if int(r['n']) == n]
        ys = [num(r['fn']) for r in R if int(r['n']) == n]
        # break the line at undefined points and at jumps of the map
        seg_x, seg_y = [], []
        for x, y in zip(xs, ys):
            if y != y or (seg_y and abs(y - seg_y[-1]) > 0.05):
                if seg_x:
                    ax.plot(seg_x, seg_y, color=colours.get(n, 'm'), lw=1)
                seg_x, seg_y = [], []
            if y == y:
                seg_x.append(x)
                seg_y.append(y)
        if seg_x:
            ax.plot(seg_x, seg_y, color=colours.get(n, 'm'), lw=1, label='$f^%d$' % n)
        else:
            ax.plot([], [], color=colours.get(n, 'm'), lw=1, label='$f^%d$' % n)
    ax.plot([ws[0], ws[-1]], [ws[0], ws[-1]], color='b', lw=1, label='$\\omega_{n+1}=\\omega_n$')
    for c in cross:
        if int(c['panel']) != pn:
            continue
        x = num(c['w'])
        st = c['stable'] == '1'
        col = colours.get(int(c['n']), 'm')
        ax.plot([x], [x], 'o', ms=5, mfc=col if st else 'none', mec=col)
    ax.set_xlim(ws[0], ws[-1])
    # y range: the w window and every finite value of f, f^2, f^3 in this panel (nothing runs off
    # the plot); written to <png>.axes.json, checked by check_report.py against the CSV
    fin = [num(r['fn']) for r in R if r['fn'] != '']
    ylo = min([ws[0]] + fin)
    yhi = max([ws[-1]] + fin)
    pad = 0.05 * (yhi - ylo)
    ax.set_ylim(ylo - pad, yhi + pad)
    limits[str(val)] = [ylo - pad, yhi + pad]
    ax.set_title('%s = %s' % (fam, val), fontsize=10)
    ax.set_xlabel(r'$\omega_n$ (rad s$^{-1}$)')
    ax.set_ylabel(r'$\omega_{n+k}$ (rad s$^{-1}$)')
    if k == 0:
        ax.plot([], [], color='red', alpha=0.35, lw=6, label='freezing set of f')
        ax.legend(fontsize=7, loc='upper left')
for k in range(len(panels), nrow * ncol):
    axs[k // ncol][k % ncol].axis('off')
others = ', '.join('%s = %s' % (k, P[k]) for k in ('tau_l', 'tau_r', 'phi', 'theta_reset') if P.get(k) not in (None, 'swept'))
fig.suptitle('Maps f, f^2, f^3 while %s varies (%s)' % (fam, others), fontsize=11)
fig.tight_layout()
fig.savefig(out, dpi=130)
import json
json.dump({'family': fam, 'ylim': limits}, open(out + '.axes.json', 'w'), indent=1)
print('wrote', out)
