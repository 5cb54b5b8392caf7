"""Section 5.2: the forced response: the Duffing approximation, harmonic balance, shooting and
continuation, brute-force sweeps, and the routes compared."""
