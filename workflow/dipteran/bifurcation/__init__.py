"""Sections 4.3-4.4: bifurcation sets, the regions I-IV, stability of the equilibria."""
