"""dipteran: the Han & Zhang dipteran flight robot model, derived, computed and audited."""
from .params import Params
from .statics import Equilibrium, equilibria, hamiltonian, moment, potential, stiffness

__all__ = ["Params", "Equilibrium", "equilibria", "hamiltonian", "moment", "potential",
           "stiffness"]
