#!/usr/bin/env python3
"""Figs. 13A-D (and the f^3 companion of Fig. 14): curves of f^n(x) = x in the (parameter, x)
plane from the continuation CSVs only, coloured by stability (blue: |(f^n)'| < 1, red: unstable);
folds (triangles) and flips (squares) marked; the freezing region (x from which a step of f^n
freezes, from ..._freeze.csv of fig13_curves) shaded.
Usage: plot_fig13.py curves.csv [events.csv] [out.png] [freeze.csv]
Continuations of the same panel at other tau_r (fig13c_tr30_curves.csv next to fig13c_curves.csv,
written by fig13_curves for Figs. 13C and 13D) are drawn too, thinner, labelled with their tau_r;
the freezing region shaded is the main file's (tau_r of its header)."""
import glob
import os
import sys
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from _dynamics_csv import read, num

cp = sys.argv[1] if len(sys.argv) > 1 else 'fig13a_curves.csv'
ep = sys.argv[2] if len(sys.argv) > 2 else cp.replace('_curves', '_events')
out = sys.argv[3] if len(sys.argv) > 3 else cp.replace('_curves.csv', '.png')
fp = sys.argv[4] if len(sys.argv) > 4 else cp.replace('_curves', '_freeze')
P, rows = read(cp)
_, ev = read(ep)
q = P.get('param', 'tau_l')
units = {'tau_l': 'N m', 'tau_r': 'N', 'phi': 'rad', 'theta_reset': 'rad'}.get(q, '')
fig, ax = plt.subplots(figsize=(7, 5))
if os.path.exists(fp):
    from matplotlib.patches import Rectangle
    PF, fz = read(fp)
    dq = (num(PF['q_max']) - num(PF['q_min'])) / (int(PF['q_steps']) - 1)
    for r in fz:
        qa = num(r[q])
        ax.add_patch(Rectangle((qa - dq / 2, num(r['w_lo'])), dq, num(r['w_hi']) - num(r['w_lo']),
                               facecolor='#f4b6b6', edgecolor='none', zorder=0))
    ax.add_patch(Rectangle((0, 0), 0, 0, facecolor='#f4b6b6', edgecolor='none',
                           label='freezing: a step of f^%s freezes from x' % PF.get('n', '1')))
stem = cp[:-len('_curves.csv')] if cp.endswith('_curves.csv') else None
family = [(cp, ep, P, rows, ev, True)]
if stem:
    for sp in sorted(glob.glob(stem + '_tr*_curves.csv')):
        Ps, rs = read(sp)
        _, es = read(sp.replace('_curves.csv', '_events.csv'))
        family.append((sp, None, Ps, rs, es, False))


def draw(rows, ev, main, label):
    wid = 1.0 if main else 0.55
    for c in sorted({int(r['curve']) for r in rows}):
        R = [r for r in rows if int(r['curve']) == c]
        for a, b in zip(R[:-1], R[1:]):
            st = a['stable'] == '1' and b['stable'] == '1'
            ax.plot([num(a[q]), num(b[q])], [num(a['x']), num(b['x'])], color='b' if st else 'r',
                    lw=(2 if st else 1) * wid, ls='-' if st else '--', alpha=1 if main else 0.8)
        if label and R:
            mid = R[len(R) // 2]
            ax.annotate(label, (num(mid[q]), num(mid['x'])), fontsize=7, color='0.25',
                        xytext=(3, 3), textcoords='offset points')
    for e in ev:
        if e['event'] == 'fold':
            ax.plot(num(e[q]), num(e['x']), 'k^', ms=7 if main else 5)
        elif e['event'] == 'flip':
            ax.plot(num(e[q]), num(e['x']), 'ks', ms=5 if main else 4, mfc='none')


for path, _, Pf, rf, ef, main in family:
    draw(rf, ef, main, ('tau_r = %s' % Pf.get('tau_r')) if len(family) > 1 else None)
if len(family) > 1:
    ax.plot([], [], color='0.4', lw=0.6, label='thin: tau_r = %s (thick: %s)' % (', '.join(f[2].get('tau_r') for f in family[1:]), P.get('tau_r')))
ax.plot([], [], 'b-', lw=2, label="stable, |(f^%s)'| < 1" % P.get('n', '1'))
ax.plot([], [], 'r--', lw=1, label='unstable')
ax.plot([], [], 'k^', label="fold ((f^n)' = 1)")
ax.plot([], [], 'ks', mfc='none', label="flip ((f^n)' = -1)")
ax.set_xlim(num(P['q_min']), num(P['q_max']))
ax.set_ylim(num(P['x_min']), num(P['x_max']))
ax.set_xlabel('%s (%s)' % (q, units))
ax.set_ylabel(r'$x$ with $f^{%s}(x) = x$ (rad s$^{-1}$)' % P.get('n', '1'))
others = ', '.join('%s = %s' % (k, P[k]) for k in ('tau_l', 'tau_r', 'phi', 'theta_reset') if P.get(k) not in (None, 'swept'))
ax.set_title('f^%s(x) = x by continuation in %s (%s)' % (P.get('n', '1'), q, others), fontsize=9)
ax.legend(fontsize=8, loc='best')
fig.tight_layout()
fig.savefig(out, dpi=140)
print('wrote', out)
