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
    what: the whole Simple suite, the corpus of real .fap files included, passes on calibrated models (rules made anew), but its known-open cases, its mirror case (mirror_on_calibrated) and its cases known open on calibrated models (sweeps_on_calibrated)
    targets: [0, 5, 6]               # broad, extreme, quad

  - id: mirror_on_calibrated
    check: calibration_simple_mirror
    what: the Simple suite's mirror case on calibrated models
    targets: [0, 5, 6]

  - id: sweeps_on_calibrated
    check: calibration_simple_known_open
    what: the Simple suite's cases known open on calibrated models only (its sweeps), on calibrated models
    known_open: "issue 12: the Simple sweeps on quad calibrated to extreme: the outer lower lip raised alone (raise_b_lip_lm_o at 930) meets the upper lip, where lip contact's correction folds a face the rule alone leaves sound, and the fold guard draws the FAP back (the Simple manifest's known_open_calibrated)"
    targets: [0, 5, 6]

  - id: degenerate_fdps_rejected
    check: calibration_degenerate
    what: unknown names, NaN, duplicates, coincident, coplanar and far-away points are clear errors

  # FIT: every fit plugin that evaluates FAP Interpolation Tables (docs/fit.md), on tables whose
  # values are worked out by hand in framework/conformance/src/fit_checks.cpp.
  - id: fit_linear_copy
    check: fit_linear_copy
    what: a linear copy (4 = 1.0 x 51) fills the child FAP and only it
    tolerance: 1.0e-12

  - id: fit_polynomial_two_parents
    check: fit_polynomial
    what: a polynomial of two parents (products, a square, a constant), not computed while a parent is missing
    tolerance: 1.0e-12

  - id: fit_impulse_term
    check: fit_impulse
    what: a numerator term with an impulse counts only while its parent FAP equals the impulse's value
    tolerance: 1.0e-12

  - id: fit_denominator
    check: fit_denominator
    what: a denominator polynomial; where it is zero the FAP is not computed (no NaN), reported once
    tolerance: 1.0e-12

  - id: fit_priority_fallback
    check: fit_priority_fallback
    what: the child is computed from its first parent when that one is available, else from the second
    tolerance: 1.0e-12

  - id: fit_transmitted_untouched
    check: fit_transmitted_untouched
    what: transmitted FAPs are never overwritten, the other FAPs of their node still computed
    tolerance: 1.0e-12

  - id: fit_malformed_refused
    check: fit_refused
    what: a cycle with no transmitted entry, a link to a missing node, a FAP outside 1..68 and term counts that do not match their lists are refused, each error naming the line, field and index

  - id: fit_shipped_tables_corpus
    check: fit_shipped_corpus
    what: each shipped table on each corpus file computes only finite values, leaves sent ones alone, and over the corpus errs less than leaving its FAPs at neutral (docs/fit.md)
    max_error_share: 0.75            # pooled mean |computed - sent| over mean |sent| of the FAPs computed
