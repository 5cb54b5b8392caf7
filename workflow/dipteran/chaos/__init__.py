"""Section 5.3: chaos. The paper's three approximations, Melnikov thresholds (as printed,
corrected, and exact for the full model), tangencies, Lyapunov exponents, basins."""
