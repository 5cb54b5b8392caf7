"""Time integration: numba kernels (RK4, DOP853, tangent-linear), the simulate API over them, and
pseudo-arclength continuation."""
