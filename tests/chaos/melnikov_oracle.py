"""An independent first-order Melnikov threshold ratio R = M0_crit/xi of system (10), for the
tests of the chaos layer (not the library's route): the free separatrix is integrated from its
symmetric point (the turning point of the homoclinic loop; theta = 0 on the upper heteroclinic
connection) until it is within EPS of the saddle, never through it, and

    R = I_C / |I_F|,  I_C = 2 int_0^oo C(theta)/xi omega^2 dT,
    I_F = 2 int_0^oo omega {sin, cos}(Omega T) dT   (homoclinic: omega odd; heteroclinic: even)

by Simpson's rule on a fine grid (the tail beyond EPS is below EPS).  PEN, the moment and C
come from the derived model (numeric.evaluate); the energy balance dH/dT = omega (F - C omega)
is the textbook Melnikov integrand (Guckenheimer & Holmes 1983, Sec. 4.5)."""
import math

import numpy as np
from scipy.integrate import simpson
from scipy.optimize import brentq

import dipteran as D
from dipteran.core.numeric import evaluate

EPS = 1e-6


def melnikov_ratio(p, Omega, orbit):
    f = p.replace(xi=0.0, M0=0.0)
    pen = lambda th: float(evaluate("potential", th, f))
    if orbit == "homoclinic":
        th3 = [e.theta for e in D.equilibria(f) if e.label == "theta3"][0]
        top = brentq(lambda th: pen(th) - pen(0.0), th3, math.pi, xtol=1e-15)
        y0, stop = (top, 0.0), D.Event("theta", EPS, direction=-1, terminal=1)
    else:
        y0 = (0.0, math.sqrt(2 * (pen(math.pi) - pen(0.0)) / p.kappa))
        stop = D.Event("theta", math.pi - EPS, direction=+1, terminal=1)
    t_end = D.simulate(f, y0, 500.0, events=[stop], rtol=1e-13, atol=1e-15).events[0].t[0]
    t = np.linspace(0.0, t_end, 20001)
    tr = D.simulate(f, y0, t_end, t_eval=t, rtol=1e-13, atol=1e-15)
    C = evaluate("damping_coefficient", tr.theta, f.replace(xi=1.0))
    I_C = 2 * simpson(C * tr.omega**2, x=t)
    wave = np.sin if orbit == "homoclinic" else np.cos
    I_F = 2 * simpson(tr.omega * wave(Omega * t), x=t)
    return I_C / abs(I_F)
