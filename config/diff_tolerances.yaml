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
rules: []
ignore:
  - "logs/**"
