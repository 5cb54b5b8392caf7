"""Sections 3 and 4.1-4.2 of the paper: potential, moment, stiffness, Hamiltonian, equilibria."""
from dipteran.statics.landscape import (DPS, Equilibrium, cusp_limits, equilibria, hamiltonian,
                                        moment, potential, stiffness)

__all__ = ["DPS", "Equilibrium", "cusp_limits", "equilibria", "hamiltonian", "moment",
           "potential", "stiffness"]
