#!/usr/bin/env python3
"""Interventions as maps a clinician can read (`fog interventions`), from its CSVs only.
Usage: plot_interventions.py CADENCE.csv STEP_LENGTH.csv PUSH_OFF.csv SWAY.csv OUT.png
Panels 1-3: the proven safe-walking band J (shaded: every speed in it walks forever) and the proven
basin boundary w* (line: speeds faster than it reach fast walking) against the intervention
parameter; a star where "no slow walking" is proven (every speed slower than w*, or every speed
outside J's basin, freezes: no low-speed orbit survives). Speeds are |w| (rad/s). Panel 4 (sway): the
proven fate of each initial speed at the base parameters and the boundary |w*|."""
import sys
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from _dynamics_csv import read, num

paths = sys.argv[1:5]
out = sys.argv[5]
titles = {'cadence': 'Cadence cueing: f1 = f2 (Hz)', 'step-length': 'Step length: |theta_reset| (rad)',
          'push-off': 'Push-off training: tau_r (N)'}
fig, axs = plt.subplots(2, 2, figsize=(11, 8))
for ax, path in zip(axs.flat[:3], paths[:3]):
    P, rows = read(path)
    iv = P.get('intervention', '?')
    col = P.get('parameter', '?')
    x = [abs(num(r[col])) if iv == 'step-length' else num(r[col]) for r in rows]
    blo = [-num(r['band_hi']) for r in rows]
    bhi = [-num(r['band_lo']) for r in rows]
    ax.fill_between(x, blo, bhi, color='C2', alpha=0.35, step=None, label='proven safe band J (|w|)')
    ax.plot(x, [-num(r['fast_lo']) for r in rows], 'C2-', lw=1, label='fast walking fixed point')
    bx = [xi for xi, r in zip(x, rows) if r['boundary_status'] == 'proven']
    by = [-num(r['boundary_lo']) for r in rows if r['boundary_status'] == 'proven']
    ax.plot(bx, by, 'C3o-', ms=3, label='proven basin boundary |w*|')
    nx = [xi for xi, r in zip(x, rows) if r['no_slow_walking'] == 'proven']
    ax.plot(nx, [0.1] * len(nx), 'k*', ms=8, label='no slow walking (proven)')
    ax.set_xlabel(titles.get(iv, col))
    ax.set_ylabel('|w| (rad/s)')
    ax.set_ylim(0, max(bhi + [1.0]) * 1.08)
    ax.legend(fontsize=7, loc='upper left')
    ax.set_title(iv, fontsize=10)
ax = axs.flat[3]
P, rows = read(paths[3])
colors = {'safe_band': 'C2', 'enters_band': 'C0', 'freezes_or_stays_slow': 'C3', 'undecided': '0.6'}
labels = {'safe_band': 'in the safe band', 'enters_band': 'enters the band (proven)',
          'freezes_or_stays_slow': 'freezes or stays slow (proven)', 'undecided': 'undecided'}
for fate in colors:
    xs = [-num(r['w0']) for r in rows if r['proven_fate'] == fate]
    if xs:
        ax.plot(xs, [1] * len(xs), 'o', color=colors[fate], ms=5, label=labels[fate])
    xe = [-num(r['w0']) for r in rows if r['proven_fate'] == fate and r['explore_fate'] in ('fast',)]
    if xe:
        ax.plot(xe, [0.9] * len(xe), '|', color=colors[fate], ms=8)
bl = [num(r['boundary_lo']) for r in rows if r['boundary_lo']]
if bl:
    ax.axvline(-bl[0], color='C3', lw=1)
    ax.text(-bl[0], 1.08, ' |w*| = %.6f rad/s' % -bl[0], fontsize=8, color='C3')
ax.axvline(0.45, color='k', lw=0.8, ls=':')
ax.text(0.45, 0.8, 'paper: 0.45 ', fontsize=8, ha='right')
ax.set_ylim(0.7, 1.2)
ax.set_yticks([])
ax.set_xlabel('initial speed |w0| (rad/s) (ticks: the double walk reaches fast walking)')
ax.legend(fontsize=7, loc='lower right')
ax.set_title('sway: tau_l = %s, tau_r = %s, phi = %s' % (P.get('tau_l'), P.get('tau_r'), P.get('phi')), fontsize=10)
fig.tight_layout()
fig.savefig(out, dpi=110)
