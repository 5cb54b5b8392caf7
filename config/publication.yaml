# The publication grids of the chunked sweeps, layered over config/config.yaml:
#   snakemake --configfile config/publication.yaml [--profile profiles/slurm]
figures:
  ext_lyapunov_map: {fidelity: publication}
  ext_basins: {fidelity: publication}
  ext_region_map: {alpha: {n: 1201}, beta: {n: 1201}, chunk: 1201}
