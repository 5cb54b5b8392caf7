"""Shared layout helpers of the figure modules (panels, phase portraits, surfaces, branches)."""
