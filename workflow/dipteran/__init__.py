"""dipteran: the Han & Zhang dipteran flight robot model, derived, computed and audited."""
from dipteran.free.conservative import FreeOrbit, period
from dipteran.forced.shooting import BifurcationPoint, OrbitBranch, PeriodicOrbit, continue_orbits, periodic_orbit
from dipteran.integrate.simulate import Ensemble, Event, Trajectory, simulate, simulate_ensemble
from dipteran.core.params import Params
from dipteran.bifurcation.regions import Region, region
from dipteran.statics.landscape import Equilibrium, equilibria, hamiltonian, moment, potential, stiffness

__all__ = ["Params", "Equilibrium", "equilibria", "hamiltonian", "moment", "potential",
           "stiffness", "simulate", "simulate_ensemble", "Event", "Trajectory", "Ensemble",
           "period", "FreeOrbit", "region", "Region",
           "periodic_orbit", "continue_orbits", "PeriodicOrbit", "OrbitBranch", "BifurcationPoint"]
