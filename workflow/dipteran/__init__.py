"""dipteran: the Han & Zhang dipteran flight robot model, derived, computed and audited."""
from .conservative import FreeOrbit, period
from .forced import BifurcationPoint, OrbitBranch, PeriodicOrbit, continue_orbits, periodic_orbit
from .integrate import Ensemble, Event, Trajectory, simulate, simulate_ensemble
from .params import Params
from .regions import Region, region
from .statics import Equilibrium, equilibria, hamiltonian, moment, potential, stiffness

__all__ = ["Params", "Equilibrium", "equilibria", "hamiltonian", "moment", "potential",
           "stiffness", "simulate", "simulate_ensemble", "Event", "Trajectory", "Ensemble",
           "period", "FreeOrbit", "region", "Region",
           "periodic_orbit", "continue_orbits", "PeriodicOrbit", "OrbitBranch", "BifurcationPoint"]
