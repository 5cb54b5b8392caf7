# Tolerances for comparing a rebuilt results/ tree with the committed one
# (python -m dipteran.diffing REFERENCE CANDIDATE --report DIR --tolerances this-file).
#
# defaults: csv numeric columns pass when numpy.isclose(candidate, reference, rtol, atol);
#           png images pass when the RMS pixel difference (0-255 scale) is <= rms.
# rules:    per-file overrides, first matching glob wins; keys glob, rtol, atol, rms,
#           mode (bytes | text | skip) and a mandatory why: saying why the file needs it.
#           A glob without "/" matches the file name at any depth ("*.svg").
#           Write exponents with a dot (1.0e-6): YAML 1.1 reads 1e-6 as a string.
# ignore:   globs of files never compared.
defaults:
  csv:
    rtol: 1.0e-9
    atol: 1.0e-12
  png:
    rms: 1.0
# The rules below are the tolerance layer's: they serve where the committed bytes cannot be
# expected (another architecture or OS; on x86-64 Linux the rebuild must equal the committed
# bytes, see dipteran.pipeline.diffing.compare_layered). Each tolerance is what the quantity's
# own conditioning allows, checked against a real sample of machine noise
# (tests/pipeline/test_comparison.py, ../shared/reference-rebuilds).
rules:
  - glob: "data/ext_tangency.csv"
    rtol: 2.0e-3
    atol: 1.0e-9
    why: the first tangency of the saddle orbit's manifolds is found to its bracket (column z,
      its error, written to 2 digits); the separations d near a tangency are the difference of
      two nearly equal manifold positions, so an ulp in the orbit moves them by ~1e-4 relative
  - glob: "experiment/fit.csv"
    rtol: 5.0e-2
    atol: 1.0e-12
    why: standard errors (covariance and bootstrap) are known to a few per cent and written to
      2 digits, so the last one can flip; the fitted values move far less (least-squares optimum,
      ftol 1e-10)
  - glob: "*ext_poincare.*"
    mode: skip
    why: points of a chaotic orbit; a last-bit difference grows like exp(lambda t), so after the
      transient the points are another sample of the same attractor and no digit of a point is
      stable (seen from the AVX-512 machine's libm and loops to the pinned SSE2 ones - every
      point moved, the PNG by RMS 23); on x86-64 the bytes layer holds them
  - glob: "*ext_lyapunov_map.*"
    mode: skip
    why: each cell is the largest exponent over 2 starts after 300 periods; cells on the border
      of chaos and those whose starts fall in coexisting attractors flip between machines
      (seen, same move as ext_poincare - 102 of 1640 exponents, the PNG by RMS 9, the map's
      regions unchanged), so no per-cell tolerance holds; on x86-64 the bytes layer holds them
  - glob: "experiment/*.csv"
    rtol: 1.0e-5
    atol: 1.0e-12
    why: fits of the bench data stop at the optimiser's tolerance, and the predictions and
      residuals are drawn from those fitted values
  - glob: "tables/experiment_residuals.csv"
    rtol: 1.0e-5
    atol: 1.0e-12
    why: residual statistics of the fits above, known as far as the fitted values are
  - glob: "data/fig23.csv"
    rtol: 1.0e-5
    atol: 1.0e-12
    why: the free-release figure draws the fitted values and their predictions (experiment/)
  - glob: "data/fig24.csv"
    rtol: 1.0e-5
    atol: 1.0e-12
    why: the forced-sweep figure draws the fitted values and their predictions (experiment/)
  - glob: "data/ext_forced_response.csv"
    rtol: 1.0e-5
    atol: 1.0e-9
    why: periodic orbits by shooting to tol 1e-10 and continued through folds, where an
      amplitude is ill-conditioned in the frequency (dA/dOmega infinite at the fold); the strobe
      change of a settled sweep point (z, ~1e-9) is a convergence residual written to 2 digits
  - glob: "data/*.csv"
    rtol: 1.0e-7
    atol: 1.0e-10
    why: curves from quadratures, root finding and Chebyshev fits at double precision whose
      refinement (bisection where log R is steep, event location) branches on the last bits;
      a curve drawn through the same points to 1e-7 relative is the same curve; near a zero of
      a curve its values are known absolutely, to ~1e-11 (fig22's moment near M_s = 0)
  - glob: "*.svg"
    mode: skip
    why: the vector copy of the PNG beside it, whose numbers are the CSV beside both; each of
      those is compared
  - glob: "forced/ext_forced_response.json"
    mode: skip
    why: the gathered records whose plotted numbers are data/ext_forced_response.csv, compared
  - glob: "report/*"
    mode: skip
    why: assembled from the captions and tables, whose numbers come from the CSVs compared here
ignore:
  - "logs/**"
