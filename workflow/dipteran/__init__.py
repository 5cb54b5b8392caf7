"""dipteran: the Han & Zhang dipteran flight robot model, derived, computed and audited.

The public names are imported on first use (PEP 562 module __getattr__), so `import dipteran`
costs no sympy, scipy or numba work: a pipeline job or a test pays only for what it touches."""
from importlib import import_module

#: public name -> the module that defines it
_HOME = {
    "Params": "dipteran.core.params",
    "Equilibrium": "dipteran.statics.landscape",
    "equilibria": "dipteran.statics.landscape",
    "hamiltonian": "dipteran.statics.landscape",
    "moment": "dipteran.statics.landscape",
    "potential": "dipteran.statics.landscape",
    "stiffness": "dipteran.statics.landscape",
    "simulate": "dipteran.integrate.simulate",
    "simulate_ensemble": "dipteran.integrate.simulate",
    "Event": "dipteran.integrate.simulate",
    "Trajectory": "dipteran.integrate.simulate",
    "Ensemble": "dipteran.integrate.simulate",
    "period": "dipteran.free.conservative",
    "FreeOrbit": "dipteran.free.conservative",
    "region": "dipteran.bifurcation.regions",
    "Region": "dipteran.bifurcation.regions",
    "periodic_orbit": "dipteran.forced.shooting",
    "continue_orbits": "dipteran.forced.shooting",
    "PeriodicOrbit": "dipteran.forced.shooting",
    "OrbitBranch": "dipteran.forced.shooting",
    "BifurcationPoint": "dipteran.forced.shooting",
    "melnikov_threshold": "dipteran.chaos.melnikov_exact",
    "tangency": "dipteran.chaos.tangency",
    "Tangency": "dipteran.chaos.tangency",
    "lyapunov": "dipteran.chaos.lyapunov",
    "Exponents": "dipteran.chaos.lyapunov",
}

__all__ = list(_HOME)


def __getattr__(name: str):
    """A public name (imported from its module on first use) or a subpackage."""
    if name in _HOME:
        value = getattr(import_module(_HOME[name]), name)
        globals()[name] = value
        return value
    try:
        return import_module(f"{__name__}.{name}")
    except ModuleNotFoundError as err:
        if err.name != f"{__name__}.{name}":
            raise
        raise AttributeError(f"module 'dipteran' has no attribute {name!r}; public names: "
                             f"{__all__}") from None


def __dir__():
    return sorted(set(globals()) | set(__all__))
