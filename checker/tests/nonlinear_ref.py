# Reference values for fog-check --self-test-nonlinear (checker/src/nonlinear.cpp):
# the nonlinear step (Eq. 10) from w = -0.42 at the defaults, with its variational equation,
# by mpmath (odefun) at 50 digits; run: python3 checker/tests/nonlinear_ref.py
# 40-digit reference for the nonlinear step (mpmath odefun: Taylor series integrator at mp.dps)
from mpmath import mp, mpf, sin, cos, pi, odefun, findroot
mp.dps = 50
g, l, m = mpf('9.8'), mpf('0.6'), mpf(70)
thr = mpf('-0.1'); thh = 2*abs(thr); tl, tr = mpf(5), mpf(35); phi = -pi/2
k2 = g/l; A = tl/(m*l*l); B = tr*sin(thh)/(m*l); W1 = W2 = 2*pi
def F(t, y):
    th, om, thw, omw = y
    return [om, k2*sin(th) + A*(sin(W1*t+phi)+1) - B*(sin(W2*t)+1), omw, k2*cos(th)*thw]
for w in [mpf('-0.42')]:
    sol = odefun(F, 0, [-thr, w, mpf(0), mpf(1)])
    T = findroot(lambda t: sol(t)[0] - thr, mpf('0.7384'))
    th, om, thw, omw = sol(T)
    G = A*(sin(W1*T+phi)+1) - B*(sin(W2*T)+1)
    dT = -thw/om
    f = cos(thh)*om
    fp = cos(thh)*(omw + (k2*sin(thr) + G)*dT)
    for name, v in [('T', T), ('f', f), ('fp', fp), ('dT', dT)]:
        print(name, mp.nstr(v, 42))
# a freeze: from w = -0.1 omega reaches 0 while theta > theta_reset; its first zero
w = mpf('-0.1')
sol = odefun(F, 0, [-thr, w, mpf(0), mpf(1)])
tz = findroot(lambda t: sol(t)[1], mpf('0.1'))
print('t_freeze', mp.nstr(tz, 42), 'theta', mp.nstr(sol(tz)[0], 20))
