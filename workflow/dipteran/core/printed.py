"""Every numbered equation of Han & Zhang exactly as printed, typos kept (the "printed" view).

Nothing here is corrected: an audit compares these parts with an independent derivation.
The paper numbers two equations "(13)": "13a" (PEN_1, PEN_2) and "13b" (M_s).

Conventions:
- (1)-(6): the angle is the function ``th = theta(t)``; its derivatives are ``th.diff(t)``.
- (9)-(64): theta, omega are plain symbols; d(theta)/dT is ``thp``, d2(theta)/dT2 is ``thpp``,
  d(omega)/dT is ``omp``.
- A printed "±" is split into parts ".plus"/".minus"; for the eigenvalue pairs (27), (28),
  (30) both signs are kept in one column vector (lambda_1: upper sign, lambda_2: lower sign).
- Printed decimals are exact rationals (0.5 -> 1/2, 0.75 -> 3/4). Sympy's automatic
  canonicalisation is kept (e.g. |alpha + beta| becomes alpha + beta, alpha and beta being positive).
- A set part holds the expression that the set's condition sets to zero (or, for (42),
  (43), the printed energy interval).
- kind: "definition" names a quantity, "relation" is a printed equality/inequality,
  "solution" a closed form solving an earlier equation, "set", "integral".
"""
from dataclasses import dataclass

import sympy as sp

from dipteran.core.symbols import (
    A_p, B, H, I, K, M0, Omega, Omega_n, T, T0, a, alpha, b, beta, c, d, epsilon, g, gamma,
    k, kappa, kmod, l, lam, m, m0, n, omega, omega0, omega_n, phi, s, t, theta, theta0,
    theta_1, theta_2, theta_3, theta_4, theta_i, xi, xi0, theta_T, theta_TT, omega_T,
)

# --- symbols not in symbols.py, created here (no assumptions unless stated) ---
th = sp.Function("theta")(t)                                  # dimensional angle theta(t), (1)-(6)
KE, PE, Psi, Q, Pi = sp.symbols("KE PE Psi Q Pi")             # energies, dissipation, force, Lagrangian
dPi_dthd = sp.Symbol("dPi/dthetadot")                         # printed dPi/d(thetadot) in (5)
dPi_dth = sp.Symbol("dPi/dtheta")                             # printed dPi/dtheta in (5)
dPsi_dth = sp.Symbol("dPsi/dtheta")                           # printed dPsi/dtheta in (5)
omega_print = sp.Symbol("omega_print", positive=True)         # bare printed omega of (4)
thp, thpp, omp = theta_T, theta_TT, omega_T                   # d(theta)/dT, d2(theta)/dT2, d(omega)/dT
PEN, PEN_1, PEN_2 = sp.symbols("PEN PEN_1 PEN_2")             # potential energy (12), (13a)
M_s, F_s = sp.Symbol("M_s"), sp.Symbol("F_s")                 # moment (13b); F_s of (23)
S_i = sp.Symbol("S_i")                                        # equilibrium point (16)
K_i, K_1, K_2, K_3 = sp.symbols("K_i K_1 K_2 K_3")            # stiffness values (20)-(22), (55)
Kf = sp.Function("K")                                         # K(theta_i) of (25)-(31)
a11, a12, a21, a22 = sp.symbols("a_11 a_12 a_21 a_22")        # Jacobian entries (25)
p, q, Delta = sp.symbols("p q Delta")                         # trace, determinant, discriminant (26)-(27)
lam1, lam2 = sp.Function("lambda_1"), sp.Function("lambda_2")  # eigenvalues lambda_{1,2}(theta_i)
sn, cn, dn = sp.Function("sn"), sp.Function("cn"), sp.Function("dn")  # Jacobi elliptic functions
T_ini, T_fin = sp.symbols("T_ini T_fin")                      # (37), (40), (41)
theta_ini, theta_fin = sp.symbols("theta_ini theta_fin")      # (37)-(39)
A_f = sp.Symbol("A_f")                                        # free amplitude (39)
Omega_bare = sp.Symbol("Omega", positive=True)                # bare printed Omega of (41)
H_1, H_2 = sp.Symbol("H_1"), sp.Symbol("H_2")                 # energy levels (38), (42), (43)
H_3, H_4, H_5 = sp.symbols("H_3 H_4 H_5")                     # Hamiltonians (51), (56), (61)
theta_hom, omega_hom = sp.Function("theta_hom"), sp.Function("omega_hom")      # (52)
theta_het1, omega_het1 = sp.Function("theta_het1"), sp.Function("omega_het1")  # (57)
theta_het2, omega_het2 = sp.Function("theta_het2"), sp.Function("omega_het2")  # (62)
Mel = sp.Function("M")                                        # Melnikov function M(T_0)
R1, R2, R3 = sp.Function("R_1"), sp.Function("R_2"), sp.Function("R_3")  # thresholds (54), (59), (64)


@dataclass(frozen=True)
class Part:
    """One printed relation or expression of an equation."""
    name: str
    expr: object
    note: str = ""


@dataclass(frozen=True)
class Printed:
    """One numbered equation as printed."""
    number: str
    latex: str
    kind: str
    parts: tuple[Part, ...]
    context: str = ""


half = sp.Rational(1, 2)
sin, cos, sqrt, pi = sp.sin, sp.cos, sp.sqrt, sp.pi
_Dd = a**2 + b**2 - 2*a*b*cos(th)                      # dimensional a^2 + b^2 - 2ab cos(theta)
_D = alpha**2 + beta**2 - 2*alpha*beta*cos(theta)      # dimensionless alpha^2 + beta^2 - 2 alpha beta cos(theta)
_X = ((alpha**2 + beta**2)*(1 + gamma)**2 - 1)/(2*alpha*beta*(1 + gamma)**2)  # argument of arccos in (17), (22)
_int32 = 1/sqrt(2*H - (sqrt(_D) - 1)**2 - gamma*(1 - cos(theta)))  # integrand of (32), (37)

EQUATIONS: dict[str, Printed] = {}


def _eq(number, kind, latex, context, *parts):
    """Register equation `number`; each part is (label or "", expr, note)."""
    EQUATIONS[number] = Printed(number, latex, kind, tuple(
        Part(f"{number}.{label}" if label else number, expr, note) for label, expr, note in parts),
        context)


_eq("1", "definition", r"KE = I\dot{\theta}^2 \tag{1}",
    "Total rotational kinetic energy stored in the mass.",
    ("", sp.Eq(KE, I*th.diff(t)**2), "printed without a factor 1/2; overdot = d/dt"),
    ("I", sp.Eq(I, 2*m*d**2), "printed below (1): polar mass moment of inertia about O"))
_eq("2", "definition", r"PE = k\left(\sqrt{a+b-2ab\cos\theta} - l\right)^2 + 2mgd \tag{2}",
    "Nonlinear total potential energy stored in the springs.",
    ("", sp.Eq(PE, k*(sqrt(a + b - 2*a*b*cos(th)) - l)**2 + 2*m*g*d),
     "printed a+b under the root (not a^2+b^2)"))
_eq("3", "definition",
    r"\Psi = \frac{1}{2}\frac{c\dot{\theta}^2(ab\sin\theta)^2}{a^2+b^2-2ab\cos\theta} \tag{3}",
    "Nonlinear (Rayleigh) dissipation function of the dampers.",
    ("", sp.Eq(Psi, half*c*th.diff(t)**2*(a*b*sin(th))**2/_Dd), "function of theta and thetadot"))
_eq("4", "definition", r"Q = 2m_0 \sin(\omega t + \varphi) \quad (4)",
    "Generalized external moment of the sinusoidal excitation.",
    ("", sp.Eq(Q, 2*m0*sin(omega_print*t + phi)),
     "printed bare omega (omega_print) where (6) has omega_0, and a factor 2 that (6) lacks; "
     "m_0, omega, phi: moment amplitude, driving frequency, phase"))
_eq("5", "relation",
    r"\frac{d}{dt}\left(\frac{\partial \Pi}{\partial \dot{\theta}}\right) - \frac{\partial \Pi}{\partial \theta} + \frac{\partial \Psi}{\partial \theta} = Q \quad (5)",
    "Euler-Lagrange equation used to obtain the governing equation.",
    ("", sp.Eq(sp.Derivative(dPi_dthd, t) - dPi_dth + dPsi_dth, Q),
     "Psi differentiated by theta (printed), not by thetadot; substitute the three partial "
     "derivatives (functions of t) for the dPi/.. and dPsi/.. symbols, then doit()"),
    ("Pi", sp.Eq(Pi, KE - PE), "printed below (5): Lagrange function"))
_eq("6", "relation",
    r"I\ddot{\theta} + \frac{c\dot{\theta}(ab\sin\theta)^2}{a^2 + b^2 - 2ab\cos\theta} + \left(kab\left(1 - \frac{l}{\sqrt{a^2 + b^2 - 2ab\cos\theta}}\right) + 2mg\right)\sin\theta = m_0 \sin(\omega_0 t + \varphi) \quad (6)",
    "Dimensional governing equation from Eqs. (1)-(5) via the Lagrange equation (5).",
    ("", sp.Eq(I*th.diff(t, 2) + c*th.diff(t)*(a*b*sin(th))**2/_Dd
               + (k*a*b*(1 - l/sqrt(_Dd)) + 2*m*g)*sin(th), m0*sin(omega0*t + phi)),
     "I = 2md^2; printed 2mg (no d) and m_0 (no factor 2), omega_0 where (4) has omega"))
_eq("7", "definition",
    r"\alpha = \frac{a}{l},\ \beta = \frac{b}{l},\ \gamma = \frac{2mg}{kl^2},\ \kappa = \frac{I}{ml^2},\ \omega_n = \sqrt{\frac{k}{m}},\ \xi = \frac{c}{2\sqrt{mk}},\ M_0 = \frac{m_0}{kl^2},\ \Omega_0 = \frac{\omega_0}{\omega_n} \quad (7)",
    "Dimensionless geometrical and physical parameters.",
    ("alpha", sp.Eq(alpha, a/l), "geometrical factor"),
    ("beta", sp.Eq(beta, b/l), "geometrical factor"),
    ("gamma", sp.Eq(gamma, 2*m*g/(k*l**2)), "gravitation coefficient"),
    ("kappa", sp.Eq(kappa, I/(m*l**2)), "ratio of moment of inertia"),
    ("omega_n", sp.Eq(omega_n, sqrt(k/m)), "natural frequency"),
    ("xi", sp.Eq(xi, c/(2*sqrt(m*k))), "damping ratio"),
    ("M0", sp.Eq(M0, m0/(k*l**2)), "dimensionless excitation torque"),
    ("Omega0", sp.Eq(Omega, omega0/omega_n), "forcing frequency ratio"))
_eq("8", "definition", r"\theta = \frac{\theta kl}{mg},\ T = \omega_n t \quad (8)",
    "Dimensionless angle and time.",
    ("theta", sp.Eq(theta, theta*k*l/(m*g)), "printed as is (theta on both sides)"),
    ("T", sp.Eq(T, omega_n*t), "dimensionless time"))
_eq("9", "relation",
    r"\kappa\ddot{\theta} + \frac{2\xi(\alpha\beta\sin\theta)^2}{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta}\dot{\theta} + \left(\gamma + \alpha\beta\left(1 - \frac{1}{\sqrt{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta}}\right)\right)\sin\theta = M_0 \sin(\Omega_0 T + \varphi) \quad (9)",
    "Non-dimensional form of (6) obtained with (7) and (8).",
    ("", sp.Eq(kappa*thpp + 2*xi*(alpha*beta*sin(theta))**2/_D*thp
               + (gamma + alpha*beta*(1 - 1/sqrt(_D)))*sin(theta), M0*sin(Omega*T + phi)),
     "overdot = d/dT"))
_eq("10", "relation",
    r"\begin{cases} \dot{\theta} = \omega \\ \kappa\dot{\omega} = -\frac{2\xi\omega(\alpha\beta\sin\theta)^2}{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta} - \left(\gamma + \alpha\beta\left(1 - \frac{1}{\sqrt{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta}}\right)\right)\sin\theta + M_0 \sin(\Omega_0 T + \varphi) \end{cases} \quad (10)",
    "First-order form of the perturbed system (the text says it replaces 'Eq. (10)', sic).",
    ("theta", sp.Eq(thp, omega), ""),
    ("omega", sp.Eq(kappa*omp, -2*xi*omega*(alpha*beta*sin(theta))**2/_D
                    - (gamma + alpha*beta*(1 - 1/sqrt(_D)))*sin(theta) + M0*sin(Omega*T + phi)),
     "omega: dimensionless angular velocity"))
_eq("11", "relation",
    r"\begin{cases} \dot{\theta} = \omega \\ \kappa\dot{\omega} = -\left(\alpha\beta\left(1 - \dfrac{1}{\sqrt{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta}}\right) + \gamma\right)\sin\theta \end{cases} \quad (11)",
    "Unperturbed system, for xi = 0 and M_0 = 0.",
    ("theta", sp.Eq(thp, omega), "for xi = 0, M_0 = 0"),
    ("omega", sp.Eq(kappa*omp, -(alpha*beta*(1 - 1/sqrt(_D)) + gamma)*sin(theta)),
     "for xi = 0, M_0 = 0"))
_eq("12", "definition",
    r"PEN = 0.5\left(\sqrt{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta} - 1\right)^2 + \gamma(1 - \cos\theta) \quad (12)",
    "Nonlinear potential energy, by integrating (11).",
    ("", sp.Eq(PEN, half*(sqrt(_D) - 1)**2 + gamma*(1 - cos(theta))),
     "theta real; alpha, beta positive"))
_eq("13a", "definition",
    r"\begin{cases} PEN_1 = 0.5(1-|\alpha-\beta|)^2 \\ PEN_2 = 0.5(1-|\alpha+\beta|)^2 \end{cases} \quad (13)",
    "Potential energy at the equilibrium angles of (11) for gamma = 0.",
    ("PEN1", sp.Eq(PEN_1, half*(1 - sp.Abs(alpha - beta))**2), "for gamma = 0; PEN_1 = PEN(theta = 0)"),
    ("PEN2", sp.Eq(PEN_2, half*(1 - sp.Abs(alpha + beta))**2),
     "for gamma = 0; PEN_2 = PEN(theta = +-pi)"))
_eq("13b", "definition",
    r"M_s = \alpha\beta\sin\theta\left(1-1/\sqrt{\alpha^2+\beta^2-2\alpha\beta\cos\theta}\right)+\gamma\sin\theta \quad (13)",
    "Dimensionless nonlinear moment of the spring force about O for the free system (11).",
    ("", sp.Eq(M_s, alpha*beta*sin(theta)*(1 - 1/sqrt(_D)) + gamma*sin(theta)), ""))
_eq("14", "definition",
    r"H = \frac{1}{2}\kappa\omega^2 + \frac{1}{2}\left(\sqrt{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta} - 1\right)^2 + \gamma(1 - \cos\theta) \tag{14}",
    "Hamilton function (total mechanical energy) of the free system (11).",
    ("", sp.Eq(H, half*kappa*omega**2 + half*(sqrt(_D) - 1)**2 + gamma*(1 - cos(theta))),
     "kappa, alpha, beta positive, gamma >= 0"))
_eq("15", "set", r"E=\{(\theta,\alpha,\beta)\,|\,M_s(\theta,\alpha,\beta)=0\} \quad (15)",
    "Set E of equilibrium angular positions, where the elastic moment vanishes.",
    ("", M_s, "condition M_s(theta, alpha, beta) = 0, M_s of (13b); theta real, alpha, beta positive"))
_eq("16", "definition", r"S_i=(\theta_i,0) \quad (16)",
    "Equilibrium points obtained by solving (15).",
    ("", sp.Eq(S_i, sp.Tuple(theta_i, 0)), "i = 1, 2, 3, 4"))
_eq("17", "solution",
    r"\begin{cases} \theta_1 = 2n\pi \\ \theta_2 = (2n+1)\pi \\ \theta_3 = 2n\pi + \arccos\left(\dfrac{(\alpha^2+\beta^2)(1+\gamma)^2 - 1}{2\alpha\beta(1+\gamma)^2}\right) \\ \theta_4 = 2n\pi - \arccos\left(\dfrac{(\alpha^2+\beta^2)(1+\gamma)^2 - 1}{2\alpha\beta(1+\gamma)^2}\right) \end{cases} \quad (17)",
    "Closed-form static equilibrium angles theta_i.",
    ("theta1", sp.Eq(theta_1, 2*n*pi), "n in Z"),
    ("theta2", sp.Eq(theta_2, (2*n + 1)*pi), "n in Z"),
    ("theta3", sp.Eq(theta_3, 2*n*pi + sp.acos(_X)), "n in Z"),
    ("theta4", sp.Eq(theta_4, 2*n*pi - sp.acos(_X)), "n in Z"))
_eq("18", "definition",
    r"K = \left(\alpha\beta + \gamma - \frac{\alpha\beta}{(\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta)^{1/2}}\right)\cos\theta + \frac{(\alpha\beta\sin\theta)^2}{(\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta)^{3/2}} \quad (18)",
    "Nonlinear stiffness K = dM_s/dtheta.",
    ("", sp.Eq(K, (alpha*beta + gamma - alpha*beta/_D**half)*cos(theta)
               + (alpha*beta*sin(theta))**2/_D**sp.Rational(3, 2)), "K = dM_s/dtheta (text)"))
_eq("19", "set", r"B_0 = \{(\alpha, \beta, \gamma) \,|\, K = 0\} \tag{19}",
    "Bifurcation set of zero stiffness (text: 'stiffness of Eq. (17)', sic).",
    ("", K, "condition K = 0, K of (18); alpha >= 0, beta >= 0, gamma real"))
_eq("20", "definition",
    r"K_i = (\alpha\beta + \gamma)\cos\theta_i - \frac{\alpha\beta\cos\theta_i}{(\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta_i)^{1/2}} + \frac{(\alpha\beta\sin\theta_i)^2}{(\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta_i)^{3/2}} \quad (20)",
    "Stiffness at the equilibrium angles theta_i.",
    ("", sp.Eq(K_i, (alpha*beta + gamma)*cos(theta_i)
               - alpha*beta*cos(theta_i)/(alpha**2 + beta**2 - 2*alpha*beta*cos(theta_i))**half
               + (alpha*beta*sin(theta_i))**2
               / (alpha**2 + beta**2 - 2*alpha*beta*cos(theta_i))**sp.Rational(3, 2)),
     "theta_i of (16), i = 1..4"))
_eq("21", "relation",
    r"\begin{cases} K_1 = \left((\alpha\beta + \gamma) - \dfrac{\alpha\beta}{|\alpha - \beta|}\right) \\ K_2 = -\left((\alpha\beta + \gamma) - \dfrac{\alpha\beta}{|\alpha + \beta|}\right) \end{cases} \quad (21)",
    "Stiffness at theta_1 and theta_2 (text: substituting into 'Eq. (19)', sic).",
    ("K1", sp.Eq(K_1, (alpha*beta + gamma) - alpha*beta/sp.Abs(alpha - beta)), "at theta_1"),
    ("K2", sp.Eq(K_2, -((alpha*beta + gamma) - alpha*beta/sp.Abs(alpha + beta))), "at theta_2"))
_eq("22", "relation",
    r"K_3 = \frac{\left(\alpha\beta\left(1 - \left(\dfrac{(\alpha^2 + \beta^2)(1+\gamma)^2 - 1}{2\alpha\beta(1+\gamma)^2}\right)^2\right)\right)}{\left(\alpha^2 + \beta^2 - \dfrac{(\alpha^2 + \beta^2)(1+\gamma)^2 - 1}{(1+\gamma)^2}\right)^{3/2}} \quad (22)",
    "Closed-form stiffness K_3 at theta_3 (text: substituting into 'Eq. (19)', sic).",
    ("", sp.Eq(K_3, alpha*beta*(1 - _X**2)
               / (alpha**2 + beta**2 - ((alpha**2 + beta**2)*(1 + gamma)**2 - 1)/(1 + gamma)**2)
               ** sp.Rational(3, 2)),
     "K_3 > 0; text: K_4 = K_3 by symmetry"))
_eq("23", "set", r"B = \{(\alpha, \beta, \gamma) | F_s = 0, K = 0\} \tag{23}",
    "Bifurcation sets for the transition of multiple stability.",
    ("F_s", F_s, "condition F_s = 0; F_s is defined nowhere else in the paper"),
    ("K", K, "condition K = 0, K of (18); alpha, beta, gamma >= 0"))
_eq("24", "set",
    r"\begin{cases} B_1 = B_{\theta=2n\pi} = \left\{(\alpha, \beta, \gamma) | \alpha\beta - \dfrac{\alpha\beta}{|\alpha - \beta|} + \gamma = 0\right\} \\ B_2 = B_{\theta=(2n+1)\pi} = \left\{(\alpha, \beta, \gamma) | \alpha\beta - \dfrac{\alpha\beta}{|\alpha + \beta|} - \gamma = 0\right\} \end{cases} \tag{24}",
    "Analytical bifurcation set surfaces B = B_1 u B_2 (text: combining Eqs. (13) and (17)).",
    ("B1", alpha*beta - alpha*beta/sp.Abs(alpha - beta) + gamma, "at theta = 2n pi; n positive integer"),
    ("B2", alpha*beta - alpha*beta/sp.Abs(alpha + beta) - gamma,
     "at theta = (2n+1) pi; n positive integer"))
_eq("25", "definition", r"J_i = \begin{pmatrix} a_{11} & a_{12} \\ a_{21} & a_{22} \end{pmatrix} \tag{25}",
    "Jacobian matrix of the conservative system (11) at the equilibria S_i.",
    ("", sp.ImmutableMatrix([[a11, a12], [a21, a22]]), "J_i, i = 1..4"),
    ("a11", sp.Eq(a11, 0), ""),
    ("a12", sp.Eq(a12, 1), ""),
    ("a21", sp.Eq(a21, -Kf(theta_i)), "printed without 1/kappa"),
    ("a22", sp.Eq(a22, 0), ""))
_eq("26", "relation", r"\det(\lambda I - J_i) = \lambda^2 - p\lambda + q = 0 \tag{26}",
    "Characteristic equation of the Jacobian (25).",
    ("", sp.Eq(lam**2 - p*lam + q, 0), "lambda: eigenvalue of J_i"),
    ("det", sp.Eq(sp.Determinant(lam*sp.eye(2) - sp.ImmutableMatrix([[a11, a12], [a21, a22]])),
                  lam**2 - p*lam + q), "I: identity matrix; J_i of (25)"),
    ("p", sp.Eq(p, a11 + a22), "p = tr(J_i)"),
    ("q", sp.Eq(q, a11*a22 - a12*a21), "q = det(J_i)"))
_eq("27", "solution",
    r"\lambda_{1,2}(\theta_i) = \frac{1}{2}(p \pm \sqrt{\Delta}) = \pm\sqrt{-K(\theta_i)} \tag{27}",
    "Eigenvalues of J_i by the quadratic formula.",
    ("quadratic", sp.Eq(sp.ImmutableMatrix([lam1(theta_i), lam2(theta_i)]),
                        sp.ImmutableMatrix([half*(p + sqrt(Delta)), half*(p - sqrt(Delta))])),
     "first equality; rows: upper, lower sign of the printed +-"),
    ("sqrt", sp.Eq(sp.ImmutableMatrix([half*(p + sqrt(Delta)), half*(p - sqrt(Delta))]),
                   sp.ImmutableMatrix([sqrt(-Kf(theta_i)), -sqrt(-Kf(theta_i))])),
     "second equality; rows: upper, lower sign of the printed +-"),
    ("Delta", sp.Eq(Delta, p**2 - 4*q), "printed below (27): discriminant; i = 1..4"))
_eq("28", "solution", r"\lambda_{1,2}(\theta_1) = \pm\sqrt{-K(\theta_1)} \tag{28}",
    "Real eigenvalue pair at the saddle equilibria S_i (i = 1, 2).",
    ("", sp.Eq(sp.ImmutableMatrix([lam1(theta_1), lam2(theta_1)]),
               sp.ImmutableMatrix([sqrt(-Kf(theta_1)), -sqrt(-Kf(theta_1))])),
     "printed theta_1 while the text says i = 1, 2; K(theta_i) < 0; rows: upper, lower sign"))
_eq("29", "definition",
    r"\begin{pmatrix} 1 & 1 \\ \sqrt{-K(\theta_1)} & -\sqrt{-K(\theta_1)} \end{pmatrix} \tag{29}",
    "Mode matrix of eigenvectors for the eigenvalues (28) at the saddles.",
    ("", sp.ImmutableMatrix([[1, 1], [sqrt(-Kf(theta_1)), -sqrt(-Kf(theta_1))]]), "K(theta_1) < 0"))
_eq("30", "solution", r"\lambda_{1,2}(\theta_i) = \pm j\sqrt{K(\theta_i)} \tag{30}",
    "Imaginary eigenvalue pair at the centres (theta_{3,4}, 0).",
    ("", sp.Eq(sp.ImmutableMatrix([lam1(theta_i), lam2(theta_i)]),
               sp.ImmutableMatrix([sp.I*sqrt(Kf(theta_i)), -sp.I*sqrt(Kf(theta_i))])),
     "i = 3, 4; j = sqrt(-1); K(theta_{3,4}) > 0; text: region 'VI' (sic); rows: upper, lower sign"))
_eq("31", "definition",
    r"\begin{pmatrix} 1 & 1 \\ j\sqrt{-K(\theta_1)} & -j\sqrt{-K(\theta_1)} \end{pmatrix} \tag{31}",
    "Matrix of complex eigenvectors for the eigenvalues (30) at the centres.",
    ("", sp.ImmutableMatrix([[1, 1], [sp.I*sqrt(-Kf(theta_1)), -sp.I*sqrt(-Kf(theta_1))]]),
     "printed -K(theta_1) under the root; j = sqrt(-1); K(theta_i) > 0 (i = 3, 4)"))
_eq("32", "integral",
    r"T = \int_{\theta_0}^{\theta} \frac{d\theta}{\sqrt{2H - \left(\sqrt{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta} - 1\right)^2 - \gamma(1 - \cos\theta)}} \tag{32}",
    "Period time by separation of variables (text: 'exact solution of Eq. (21)', sic).",
    ("", sp.Eq(T, sp.Integral(_int32, (theta, theta0, theta))),
     "limits theta_0 .. theta; T = 0 at theta = theta_0; H > 0 total energy; printed without kappa"))
_eq("33", "solution", r"\theta = \theta_0 \text{sn}(T, k) \tag{33}",
    "Sine-amplitude Jacobi elliptic solution based on (32).",
    ("theta", sp.Eq(theta, theta0*sn(T, kmod)), "(alpha, beta) in I, II, III; T > 0"),
    ("k", sp.Eq(kmod, 2*H/(1 - sp.Abs(alpha - beta))**2), "k in (0, 1), elliptic modulus"))
_eq("34", "solution", r"\theta = \theta_0 \text{cn}(T, k) \tag{34}",
    "Cosine-amplitude Jacobi elliptic solution based on (32).",
    ("theta", sp.Eq(theta, theta0*cn(T, kmod)), "(alpha, beta) in IV; T > 0"),
    ("k", sp.Eq(kmod, 2*H/(1 - sp.Abs(alpha - beta))**2), "k in (0, 1), elliptic modulus"))
_eq("35", "solution", r"\theta = \theta_0 \mathrm{dn}(T, k) \tag{35}",
    "Delta-amplitude Jacobi elliptic solution based on (32).",
    ("theta", sp.Eq(theta, theta0*dn(T, kmod)), "(alpha, beta) in IV; T > 0"),
    ("k", sp.Eq(kmod, (1 - sp.Abs(alpha - beta))**2/(2*H)),
     "k in (0, 1), elliptic modulus; printed inverse of the modulus of (33), (34)"))
_eq("36", "definition", r"\Omega_n = \sqrt{\frac{K}{\kappa}} \tag{36}",
    "Natural frequency of the free system (11) at the equilibrium angles theta_{1,2}.",
    ("", sp.Eq(Omega_n, sqrt(K/kappa)), "at S_{1,2}; Omega_n > 0"))
_eq("37", "integral",
    r"\int_{T_{ini}}^{T_{fin}} dT = \int_{\theta_{ini}}^{\theta_{fin}} \frac{d\theta}{\sqrt{2H - \left(\sqrt{\alpha^2 + \beta^2 - 2\alpha\beta\cos\theta} - 1\right)^2 - \gamma(1 - \cos\theta)}} \tag{37}",
    "Period integral for gamma = 0 (text: 'making use of Hamilton formula (21)', sic).",
    ("", sp.Eq(sp.Integral(1, (T, T_ini, T_fin)), sp.Integral(_int32, (theta, theta_ini, theta_fin))),
     "for gamma = 0 (text), yet gamma is printed in the integrand; 0 < T_ini < T_fin, "
     "0 < theta_ini < theta_fin, H > 0"))
_eq("38", "solution",
    r"\begin{cases} \theta_{ini} = \arccos\left(\frac{\alpha^2 + \beta^2 - (\sqrt{2H} + 1)^2}{2\alpha\beta}\right) \\ \theta_{fin} = \arccos\left(\frac{\alpha^2 + \beta^2 - (\sqrt{2H} - 1)^2}{2\alpha\beta}\right) \end{cases} \quad (38)",
    "Intersections of a closed periodic orbit of (14) with the abscissa.",
    ("ini", sp.Eq(theta_ini, sp.acos((alpha**2 + beta**2 - (sqrt(2*H) + 1)**2)/(2*alpha*beta))),
     "0 < H < H_1"),
    ("fin", sp.Eq(theta_fin, sp.acos((alpha**2 + beta**2 - (sqrt(2*H) - 1)**2)/(2*alpha*beta))),
     "0 < H < H_1"),
    ("H1", sp.Eq(H_1, half*(sp.Abs(alpha - beta) - 1)**2), "printed below (38): H_1 = H(theta = 0)"))
_eq("39", "definition", r"A_f = \frac{1}{2}|\theta_{fin} - \theta_{ini}| \quad (39)",
    "Amplitude of the free oscillation.",
    ("", sp.Eq(A_f, half*sp.Abs(theta_fin - theta_ini)), ""))
_eq("40", "definition", r"T = T_{fin} - T_{ini} \quad (40)",
    "Period of the free vibration.",
    ("", sp.Eq(T, T_fin - T_ini), ""))
_eq("41", "definition", r"\Omega = \frac{2\pi}{T_{fin} - T_{ini}} \quad (41)",
    "Frequency of the free oscillation, 2 pi over the period.",
    ("", sp.Eq(Omega_bare, 2*pi/(T_fin - T_ini)), "printed bare Omega (symbol 'Omega', not Omega_0)"))
_eq("42", "set",
    r"\begin{cases} AF_1 = \{(\Omega_n, A_f) \mid 0 < H < H_2\} \\ AF_2 = \{(\Omega_n, A_f) \mid H_2 < H\} \end{cases} \quad (42)",
    "Energy regions of the amplitude-frequency curves for parameters in regions I, II, III.",
    ("AF1", sp.And(0 < H, H < H_2), "small oscillation (text: around the centre S_1)"),
    ("AF2", H_2 < H, ""),
    ("H2", sp.Eq(H_2, half*(sp.Abs(alpha + beta) - 1)**2), "printed below (42): H_2 = H(theta_2 = pi)"))
_eq("43", "set",
    r"\begin{cases} AF_3 = \{(\Omega_n, A_f) \mid 0 < H < H_2\} \\ AF_4 = \{(\Omega_n, A_f) \mid H_1 < H < H_2\} \\ AF_5 = \{(\Omega_n, A_f) \mid H_2 < H\} \end{cases} \quad (43)",
    "Energy regions of the amplitude-frequency curves for parameters in region IV.",
    ("AF3", sp.And(0 < H, H < H_2), "printed upper bound H_2 (the text below says H < H_1)"),
    ("AF4", sp.And(H_1 < H, H < H_2), ""),
    ("AF5", H_2 < H, ""),
    ("H1", sp.Eq(H_1, half*(sp.Abs(alpha - beta) - 1)**2), "printed below (43): H_1 = H(theta_1 = 0)"))
_eq("44", "relation",
    r"\kappa\ddot{\theta} + 2\xi\omega + \Omega_n^2\left(\theta + \varepsilon\theta^3\right) = M_0\sin(\Omega_0 T + \varphi) \tag{44}",
    "Duffing approximation of the perturbed system via the topological method.",
    ("", sp.Eq(kappa*thpp + 2*xi*omega + Omega_n**2*(theta + epsilon*theta**3), M0*sin(Omega*T + phi)),
     "printed damping term 2 xi omega; phi: phase"),
    ("omega0", sp.Eq(omega0, pi*sqrt(K)), "printed below (44): omega_0 = pi sqrt(K) natural frequency"),
    ("epsilon", sp.Eq(epsilon, -K/pi), "printed below (44): nonlinear coefficient"))
_eq("45", "solution", r"\theta = A_p \sin(\Omega_0 T) \tag{45}",
    "Harmonic-balance trial solution of the perturbed system.",
    ("", sp.Eq(theta, A_p*sin(Omega*T)), ""))
_eq("46", "relation",
    r"\begin{cases} A_p(1-\kappa s^2) + \dfrac{3}{4}\varepsilon A_p^3 = \dfrac{M_0}{\Omega_0}\cos\varphi \\ 2\xi s A_p = \dfrac{M_0}{\Omega_0}\sin\varphi \end{cases} \tag{46}",
    "Harmonic balance of the sin and cos coefficients.",
    ("cos", sp.Eq(A_p*(1 - kappa*s**2) + sp.Rational(3, 4)*epsilon*A_p**3, M0/Omega*cos(phi)), ""),
    ("sin", sp.Eq(2*xi*s*A_p, M0/Omega*sin(phi)), ""),
    ("Omega_n", sp.Eq(Omega_n**2, K*pi**2), "printed below (46)"),
    ("s", sp.Eq(s, Omega/Omega_n), "printed below (46): frequency ratio (repeated below (47))"))
_eq("47", "relation",
    r"\left(\left(1-\kappa s^2 + 0.75\varepsilon A_p^3\right)^2 + (2\xi s)^2\right)A_p^2 = B^2 \tag{47}",
    "Amplitude-frequency relation after eliminating the phase.",
    ("", sp.Eq(((1 - kappa*s**2 + sp.Rational(3, 4)*epsilon*A_p**3)**2 + (2*xi*s)**2)*A_p**2, B**2),
     "printed A_p^3 inside the bracket; s = Omega_0/Omega_n"),
    ("B", sp.Eq(B, M0/Omega_n), "printed below (47)"))
_eq("48", "relation",
    r"A_p = \frac{B^2}{\sqrt{\left(1-\kappa s^2 + 0.75\varepsilon A_p^2\right)^2 + (2\xi s)^2}} \tag{48}",
    "Response amplitude A_p as a function of s, kappa, B, epsilon and xi.",
    ("", sp.Eq(A_p, B**2/sqrt((1 - kappa*s**2 + sp.Rational(3, 4)*epsilon*A_p**2)**2 + (2*xi*s)**2)),
     "printed B^2 in the numerator"))
_eq("49", "relation",
    r"\varphi = \arctan\left(\frac{2\xi s}{1-\kappa s^2 + 0.75\varepsilon A_p^2}\right) \quad (49)",
    "Phase-frequency relation of the system (44).",
    ("", sp.Eq(phi, sp.atan(2*xi*s/(1 - kappa*s**2 + sp.Rational(3, 4)*epsilon*A_p**2))), ""))
_eq("backbone", "relation", r"s=1+0.75\varepsilon a^2",
    "Backbone curve: locus of peak amplitudes (text after (49), unnumbered).",
    ("", sp.Eq(s, 1 + sp.Rational(3, 4)*epsilon*A_p**2), "printed a is the amplitude A_p"))
_eq("50", "relation",
    r"\begin{cases} \dot{\theta} = \omega \\ \kappa\dot{\omega} = -2\xi_0\omega - \theta(\theta-\theta_3)(\theta-\theta_4) + M_0\sin(\Omega_0 T) \end{cases} \quad (50)",
    "Double-well Duffing approximation with a homoclinic orbit.",
    ("theta", sp.Eq(thp, omega), ""),
    ("omega", sp.Eq(kappa*omp, -2*xi0*omega - theta*(theta - theta_3)*(theta - theta_4)
                    + M0*sin(Omega*T)), "theta_{3,4}: equilibrium angles (text: Eq. (16))"))
_eq("51", "definition",
    r"H_3 = \frac{1}{2}\omega^2 + \frac{1}{4}(\theta-\theta_3)^2(\theta-\theta_4)^2 \quad (51)",
    "First integral (Hamilton function) of (50) without damping and forcing.",
    ("", sp.Eq(H_3, half*omega**2 + sp.Rational(1, 4)*(theta - theta_3)**2*(theta - theta_4)**2),
     "theta_{3,4}: equilibrium angles"))
_eq("52", "solution",
    r"\begin{cases} \theta_{\text{hom}}(T) = \sqrt{2}\theta_3 \text{sech}(T) \\ \omega_{\text{hom}}(T) = -\sqrt{2}\theta_3 \text{sech}(T)\tanh(T) \end{cases} \quad (52)",
    "Homoclinic orbit of the autonomous system without damper and exciter.",
    ("theta", sp.Eq(theta_hom(T), sqrt(2)*theta_3*sp.sech(T)), "T > 0"),
    ("omega", sp.Eq(omega_hom(T), -sqrt(2)*theta_3*sp.sech(T)*sp.tanh(T)), "T > 0"))
_mel53 = pi*M0*Omega*sqrt(2)/theta_1*sp.sech(pi*Omega/(2*theta_1))*sin(Omega*T0)
_eq("53", "relation",
    r"M(T_0) = -\xi_0 \frac{4\theta_1^3}{3} \pm \pi M_0 \Omega_0 \frac{\sqrt{2}}{\theta_1} \text{sech}\left(\frac{\pi \Omega_0}{2\theta_1}\right) \sin(\Omega_0 T_0) \quad (53)",
    "Melnikov function of the forced system (50), by residues.",
    ("plus", sp.Eq(Mel(T0), -xi0*4*theta_1**3/3 + _mel53), "printed theta_1; |sin(Omega T_0)| <= 1"),
    ("minus", sp.Eq(Mel(T0), -xi0*4*theta_1**3/3 - _mel53), "printed theta_1; |sin(Omega T_0)| <= 1"))
_r54 = 4*theta_1**3*xi0/(3*sqrt(2)*pi*Omega)*sp.cosh(pi*Omega/(2*theta_1))
_eq("54", "relation",
    r"M_0 > \frac{4\theta_1^3 \xi_0}{3\sqrt{2}\pi\Omega_0} \cosh\left(\frac{\pi \Omega_0}{2\theta_1}\right) = R_1(\xi_0, \Omega_0) \quad (54)",
    "Chaos threshold from the simple zero of (53).",
    ("", M0 > _r54, "printed theta_1 and cosh"),
    ("R1", sp.Eq(R1(xi0, Omega), _r54), ""))
_eq("55", "relation",
    r"\begin{cases} \dot{\theta} = \omega \\ \kappa\dot{\omega} = -2\xi_0\omega - K_1\sin\theta + M_0\sin(\Omega_0 T) \end{cases} \quad (55)",
    "Simple-pendulum approximation with heteroclinic orbits.",
    ("theta", sp.Eq(thp, omega), ""),
    ("omega", sp.Eq(kappa*omp, -2*xi0*omega - K_1*sin(theta) + M0*sin(Omega*T)), ""),
    ("K1", sp.Eq(K_1, Kf(theta_1)), "printed below (55): stiffness at the equilibrium theta_1"),
    ("theta1", sp.Eq(theta_1, pi), "printed below (55)"))
_eq("56", "definition", r"H_4 = \frac{1}{2}\omega^2 + (1-\cos\theta) \quad (56)",
    "Hamilton function of the conservative pendulum system.",
    ("", sp.Eq(H_4, half*omega**2 + (1 - cos(theta))), ""))
_eq("57", "solution",
    r"\begin{cases} \theta_{\text{het1}}(T) = \pm 2\arctan(\sinh T) \\ \omega_{\text{het1}}(T) = \pm 2\operatorname{sech} T \end{cases} \quad (57)",
    "Heteroclinic orbit of (55) for xi = 0 and M_0 = 0 (text: 'homo-clinic').",
    ("theta.plus", sp.Eq(theta_het1(T), 2*sp.atan(sp.sinh(T))), "T > 0"),
    ("theta.minus", sp.Eq(theta_het1(T), -2*sp.atan(sp.sinh(T))), "T > 0"),
    ("omega.plus", sp.Eq(omega_het1(T), 2*sp.sech(T)), "T > 0"),
    ("omega.minus", sp.Eq(omega_het1(T), -2*sp.sech(T)), "T > 0"))
_mel58 = 2*pi*sp.tanh(pi*Omega/2)*sin(Omega*T0)
_eq("58", "relation",
    r"M(T_0) = -\xi_0 \frac{4\pi^3}{3} \pm 2\pi \tanh\left(\frac{\pi\Omega_0}{2}\right)\sin(\Omega_0 T_0) \quad (58)",
    "Melnikov function along the heteroclinic orbit (57), by residues.",
    ("plus", sp.Eq(Mel(T0), -xi0*4*pi**3/3 + _mel58), "printed tanh, no M_0 (text names coth)"),
    ("minus", sp.Eq(Mel(T0), -xi0*4*pi**3/3 - _mel58), "printed tanh, no M_0 (text names coth)"))
_r59 = 2*theta_3*xi0/(3*pi)*sp.coth(pi*Omega/2)
_eq("59", "relation",
    r"M_0 > \frac{2\theta_3 \xi_0}{3\pi} \coth\left(\frac{\pi\Omega_0}{2}\right) = R_2(\xi_0, \Omega_0) \quad (59)",
    "Chaos threshold from the simple zero of (58).",
    ("", M0 > _r59, "theta_3 refers to Eq. (16)"),
    ("R2", sp.Eq(R2(xi0, Omega), _r59), ""))
_eq("60", "relation",
    r"\begin{cases} \dot{\theta} = \omega \\ \kappa\dot{\omega} = -2\xi\omega - K\theta(\theta-\pi)(\theta+\pi) + M_0 \sin(\Omega_0 T) \end{cases} \quad (60)",
    "Single-well soft Duffing approximation.",
    ("theta", sp.Eq(thp, omega), ""),
    ("omega", sp.Eq(kappa*omp, -2*xi*omega - K*theta*(theta - pi)*(theta + pi) + M0*sin(Omega*T)),
     "printed xi (not xi_0); text: theta_1 = +-pi equilibrium angles"))
_eq("61", "definition", r"H_5 = \frac{1}{2}\omega^2 - \frac{1}{4}(\theta^2 - \pi^2)^2 \quad (61)",
    "Hamilton function of the autonomous system (text: 'system (61)').",
    ("", sp.Eq(H_5, half*omega**2 - sp.Rational(1, 4)*(theta**2 - pi**2)**2), ""))
_eq("62", "solution",
    r"\begin{cases} \theta_{het2}(T) = \pm 2\tanh(T) \\ \omega_{het2}(T) = \pm 2\text{sech}^2 T \end{cases} \quad (62)",
    "Heteroclinic orbit of the single-well system (text: 'homo-clinic').",
    ("theta.plus", sp.Eq(theta_het2(T), 2*sp.tanh(T)), "T > 0"),
    ("theta.minus", sp.Eq(theta_het2(T), -2*sp.tanh(T)), "T > 0"),
    ("omega.plus", sp.Eq(omega_het2(T), 2*sp.sech(T)**2), "T > 0"),
    ("omega.minus", sp.Eq(omega_het2(T), -2*sp.sech(T)**2), "T > 0"))
_mel63 = 2*pi*sp.sinh(pi*Omega/2)*sin(Omega*T0)
_eq("63", "relation",
    r"M(T_0) = -\xi_0 \frac{4\theta_1^3}{3} \pm 2\pi\sinh\left(\frac{\pi\Omega_0}{2}\right)\sin(\Omega_0 T_0) \quad (63)",
    "Melnikov function of system (60) along the heteroclinic orbit (62).",
    ("plus", sp.Eq(Mel(T0), -xi0*4*theta_1**3/3 + _mel63), "printed sinh, no M_0 (text names csch)"),
    ("minus", sp.Eq(Mel(T0), -xi0*4*theta_1**3/3 - _mel63), "printed sinh, no M_0 (text names csch)"))
_r64 = 2*theta_1*xi0/(3*pi)*sp.csch(pi*Omega/2)
_eq("64", "relation",
    r"M_0 > \frac{2\theta_1 \xi_0}{3\pi}\text{csch}\left(\frac{\pi\Omega_0}{2}\right) = R_3(\xi_0, \Omega_0) \quad (64)",
    "Chaos threshold from the simple zero of (63).",
    ("", M0 > _r64, ""),
    ("R3", sp.Eq(R3(xi0, Omega), _r64), ""))

_PARTS = {pt.name: pt for eq in EQUATIONS.values() for pt in eq.parts}


def part(name: str) -> Part:
    """The part with full name `name` (e.g. "24.B2"); KeyError naming it if unknown."""
    try:
        return _PARTS[name]
    except KeyError:
        raise KeyError(f"no printed part {name!r}") from None
