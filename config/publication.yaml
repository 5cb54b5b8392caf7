# The publication grids of the chunked Section 5.3 sweeps, layered over config/config.yaml:
#   snakemake --configfile config/publication.yaml [--profile profiles/slurm]
figures:
  ext_lyapunov_map: {fidelity: publication}
  ext_basins: {fidelity: publication}
