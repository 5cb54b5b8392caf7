"""The model itself: symbols, parameters, the Lagrangian and every expression derived from it,
the numeric callables and kernels generated from those, and the paper's equations as printed."""
