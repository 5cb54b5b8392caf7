"""The sympy symbols of the model, spelled as in the paper (one place for every name).

Dimensional quantities carry the paper's Table 1 names; dimensionless ones those of Eq. (7).
Every module (model, printed, audit) takes its symbols from here, so that an expression
written in one compares equal with the same expression written in another.
"""
import sympy as sp

# generalized coordinate and time
theta = sp.Symbol("theta", real=True)          # angle (rad)
omega = sp.Symbol("omega", real=True)          # dimensionless angular velocity d(theta)/dT
t = sp.Symbol("t", real=True)                  # dimensional time (s)
T = sp.Symbol("T", real=True)                  # dimensionless time, T = omega_n t

# dimensional parameters (Table 1)
m = sp.Symbol("m", positive=True)              # mass of one wing (kg)
d = sp.Symbol("d", positive=True)              # radius of inertia of one wing (m)
k = sp.Symbol("k", positive=True)              # stiffness of one spring (N/m)
l = sp.Symbol("l", positive=True)              # free length of one spring (m)
a = sp.Symbol("a", positive=True)              # |OA| = |OB| (m)
b = sp.Symbol("b", positive=True)              # |OC| (m)
c = sp.Symbol("c", nonnegative=True)           # viscous coefficient of one damper (N s/m)
g = sp.Symbol("g", nonnegative=True)           # gravitational acceleration (m/s^2)
m0 = sp.Symbol("m_0", nonnegative=True)        # moment amplitude on one wing (N m)
omega0 = sp.Symbol("omega_0", positive=True)   # driving frequency (rad/s)
phi = sp.Symbol("phi", real=True)              # driving phase

# dimensionless parameters (Eq. 7)
alpha = sp.Symbol("alpha", positive=True)
beta = sp.Symbol("beta", positive=True)
gamma = sp.Symbol("gamma", real=True)
kappa = sp.Symbol("kappa", positive=True)
xi = sp.Symbol("xi", nonnegative=True)
M0 = sp.Symbol("M_0", nonnegative=True)
Omega = sp.Symbol("Omega_0", positive=True)
omega_n = sp.Symbol("omega_n", positive=True)

# auxiliary symbols used by later sections of the paper
H = sp.Symbol("H", real=True)                  # energy level
K = sp.Symbol("K", real=True)                  # a stiffness value
epsilon = sp.Symbol("epsilon", real=True)      # Duffing coefficient, Eq. (44)
Omega_n = sp.Symbol("Omega_n", positive=True)  # natural frequency, Eq. (36)
s = sp.Symbol("s", positive=True)              # frequency ratio Omega_0/Omega_n
A_p = sp.Symbol("A_p", positive=True)          # response amplitude, Eq. (45)
B = sp.Symbol("B", positive=True)              # forcing level M_0/Omega_n, Eq. (47)
xi0 = sp.Symbol("xi_0", nonnegative=True)      # damping of the approximations, Eq. (50)
T0 = sp.Symbol("T_0", real=True)               # Melnikov time shift
theta0 = sp.Symbol("theta_0", real=True)       # initial angle
omega_0i = sp.Symbol("omega_0i", real=True)    # initial angular velocity (dimensionless)
theta_i = sp.Symbol("theta_i", real=True)      # an equilibrium angle
theta_1, theta_2, theta_3, theta_4 = sp.symbols("theta_1 theta_2 theta_3 theta_4", real=True)
kmod = sp.Symbol("k_mod", positive=True)       # elliptic modulus
n = sp.Symbol("n", integer=True)
lam = sp.Symbol("lambda")                      # eigenvalue
I = sp.Symbol("I", positive=True)              # polar moment of inertia (kg m^2)
# derivatives with respect to dimensionless time, as plain symbols
theta_T = sp.Symbol("theta_T", real=True)      # d(theta)/dT
theta_TT = sp.Symbol("theta_TT", real=True)    # d^2(theta)/dT^2
omega_T = sp.Symbol("omega_T", real=True)      # d(omega)/dT
