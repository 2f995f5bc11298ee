# The MPEG-4 Simple facial animation profile, as FAE checks a decoder for it: FAPs drive the
# decoder's own model (no FDP). `fae conformance --profile simple` runs the suite.
profile: simple
description: FAPs drive the decoder's own face model; no facial definition parameters.
requires:            # plugin kinds a decoder of this profile must have
  - fap_source
  - movement
  - weighting
  - fit
defaults:            # what the suite uses unless told otherwise
  weighting: fae_bounds
  fit: symmetry
  models: [builtin:2000, builtin:10000, quad]
suite: conformance/simple/manifest.yaml
