# Calibration profile conformance: the one list of cases. Every case runs on every model given
# (or the profile's) against the built-in calibration targets (broad, narrow, long_nose,
# close_set, full_lips, extreme, quad: fae fdp targets), with the kernels given (or the
# calibrator's default). Units: head heights (the model's vertical extent) for positions,
# texture units for texture coordinates.
suite: calibration
cases:
  - id: feature_points_exact
    check: calibration_exact
    what: every calibrated feature point equals its target (but those on a body holding several that disagree, reported)
    tolerance: 1.0e-6                # head heights

  - id: random_subsets
    check: calibration_subsets
    what: random subsets of every size from 3 to all (fixed seed) calibrate, exact at the points sent
    seed: 20260514
    min_size: 3
    tolerance: 1.0e-6

  - id: no_face_inverts
    check: calibration_inversion
    what: no face turns over (normal turned by more than 90 degrees), inner cavities included

  - id: distortion
    check: calibration_distortion
    what: edge-length and angle change per kernel, single level and multilevel (a report)
    target_index: 5                  # extreme

  - id: rigid_parts_rigid
    check: calibration_rigid
    what: the bodies apart from the skin (eyeballs, teeth, tongue, ...) only move (every vertex by one translation)
    tolerance: 1.0e-6                # head heights

  - id: eyelids_over_eyeballs
    check: calibration_eyeballs
    what: no skin outside an eyeball before calibration is inside it after (the lids slide over the ball)
    tolerance: 1.0e-6                # of the eyeball's radius

  - id: texture_exact_fold_free
    check: calibration_texture
    what: the texture coordinates of the feature points equal the FDP's, and the warp folds no face
    tolerance: 1.0e-6
    max_folds: 0

  - id: simple_on_calibrated
    check: calibration_simple
    what: the whole Simple suite, the corpus of real .fap files included, passes on calibrated models (rules made anew)
    targets: [0, 5, 6]               # broad, extreme, quad

  - id: degenerate_fdps_rejected
    check: calibration_degenerate
    what: unknown names, NaN, duplicates, coincident, coplanar and far-away points are clear errors
