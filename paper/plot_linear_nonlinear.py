#!/usr/bin/env python3
"""Linear against nonlinear: Fig. 9 and Fig. 14 of the small-angle map (Eq. 11, `--model ip`) and of
the map with sin(theta) (Eq. 10, `--model ip-nonlinear`) overlaid, from the CSVs that make_all.sh
writes into DIR (the same fog commands and flags for both models):

  plot_linear_nonlinear.py --dir OUT/nonlinear --out OUT/figures

  bifurcation_ip.csv, bifurcation_ip-nonlinear.csv (fog bifurcation)   -> nl_fig09_overlay.png
  period3_ip.csv, period3_ip-nonlinear.csv (fog period3-region)        -> nl_fig14_overlay.png
"""
import argparse
import os

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from _dynamics_csv import read, num

MODELS = (('ip', 'small angle (Eq. 11)', 'k'), ('ip-nonlinear', 'sin(theta) (Eq. 10)', 'tab:red'))


def fig09(d, out):
    fig, (ax, axz) = plt.subplots(2, 1, figsize=(10, 8))
    for model, label, colour in MODELS:
        P, rows = read(os.path.join(d, 'bifurcation_%s.csv' % model))
        if P.get('step_model', 'ip') != model:
            raise SystemExit('%s: step_model = %s, expected %s' % (model, P.get('step_model'), model))
        pts = [(num(r['phi']), num(r['w'])) for r in rows if r['regime'] != 'freezing' and r['w'] not in ('', 'nan')]
        q = np.array([p[0] for p in pts])
        w = np.array([p[1] for p in pts])
        for axx in (ax, axz):
            if model == 'ip':
                axx.plot(q, w, '.', color=colour, ms=2.2, alpha=0.5, mew=0)
            else:
                axx.plot(q, w, ',', color=colour, alpha=0.9)
        ax.plot([], [], '.', color=colour, ms=4, label='%s: attractor (last %s of %s iterates)' % (label, P.get('keep'), P.get('iterations')))
    ax.set_ylabel(r'$\omega_n$ after heel strike (rad s$^{-1}$)')
    ax.set_title('Fig. 9 overlaid: orbit diagram over phi, small angle (black) and sin(theta) (red); tau_l = %s N m, tau_r = %s N, w0 = %s rad/s'
                 % (P.get('tau_l'), P.get('tau_r'), P.get('w0')), fontsize=9)
    ax.legend(loc='lower left', fontsize=8)
    axz.set_xlim(-2.05, -0.6)
    axz.set_ylim(-0.6, -0.3)
    axz.set_title('low-speed band: period-doubling cascade and chaos (freezing phases blank)', fontsize=9)
    axz.set_xlabel(r'$\phi$ (rad)')
    axz.set_ylabel(r'$\omega_n$ (rad s$^{-1}$)')
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'nl_fig09_overlay.png'), dpi=150)


def grid(path):
    P, rows = read(path)
    tl = sorted({num(r['tau_l']) for r in rows})
    tr = sorted({num(r['tau_r']) for r in rows})
    stable = np.zeros((len(tr), len(tl)))
    freeze = np.zeros((len(tr), len(tl)))
    for r in rows:
        i, j = tr.index(num(r['tau_r'])), tl.index(num(r['tau_l']))
        stable[i, j] = 1 if (int(r['p3_stable']) > 0 or r['attractor_period'] == '3') else 0
        freeze[i, j] = 1 if r['regime'] == 'freezing' else 0
    return P, np.array(tl), np.array(tr), stable, freeze


def fig14(d, out):
    fig, ax = plt.subplots(figsize=(7.5, 6))
    P, tl, tr, st, fr = grid(os.path.join(d, 'period3_ip.csv'))
    dl = (tl[-1] - tl[0]) / max(1, len(tl) - 1)
    dr = (tr[-1] - tr[0]) / max(1, len(tr) - 1)
    Z = np.where(st > 0, 2, np.where(fr > 0, 1, 0))
    from matplotlib.colors import ListedColormap
    cmap = ListedColormap(['white', 'mistyrose', 'palegreen'])
    ax.imshow(Z, origin='lower', aspect='auto', cmap=cmap, vmin=-0.5, vmax=2.5, interpolation='nearest',
              extent=(tl[0] - dl / 2, tl[-1] + dl / 2, tr[0] - dr / 2, tr[-1] + dr / 2))
    ax.plot([], [], 's', color='palegreen', ms=9, label='small angle: stable period-3 orbit')
    ax.plot([], [], 's', color='mistyrose', ms=9, label='small angle: freezing from w0')
    Pn, tln, trn, stn, frn = grid(os.path.join(d, 'period3_ip-nonlinear.csv'))
    if stn.any() and not stn.all():
        ax.contour(tln, trn, stn, levels=[0.5], colors='darkgreen', linewidths=1.8)
    if frn.any() and not frn.all():
        ax.contour(tln, trn, frn, levels=[0.5], colors='tab:red', linewidths=1.5, linestyles='--')
    # the nonlinear grid points themselves, so that the comparison is visible cell by cell
    jj, ii = np.meshgrid(range(len(tln)), range(len(trn)))
    sel = stn > 0
    ax.plot(tln[jj[sel]], trn[ii[sel]], '+', color='darkgreen', ms=5, label='sin(theta): stable period-3 orbit (+, boundary solid)')
    sel = frn > 0
    ax.plot(tln[jj[sel]], trn[ii[sel]], 'x', color='tab:red', ms=4, label='sin(theta): freezing from w0 (x, boundary dashed)')
    ax.legend(fontsize=7, loc='upper left')
    ax.set_xlabel(r'$\tau_l$ (N m)')
    ax.set_ylabel(r'$\tau_r$ (N)')
    ax.set_title('Fig. 14 overlaid: period-3 orbits, small angle (filled) and sin(theta) (markers)\n(phi = %s, w0 = %s rad/s, %d x %d grid)'
                 % (P.get('phi'), P.get('w0'), len(tl), len(tr)), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'nl_fig14_overlay.png'), dpi=140)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--dir', required=True)
    ap.add_argument('--out', required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    fig09(a.dir, a.out)
    fig14(a.dir, a.out)
    print('wrote', os.path.join(a.out, 'nl_fig09_overlay.png'), 'and nl_fig14_overlay.png')


if __name__ == '__main__':
    main()
