# Simple profile conformance: the one list of cases. Each case names what it checks, the
# tolerance, and the inputs; `models: default` means the profile's models. Every case runs on
# every model given (or the profile's), with the weighting plugin given (or the profile's).
# Units: FAPU of the model for distances, radians for angles, fractions for strain.
suite: simple
cases:
  - id: neutral_bit_exact
    check: neutral
    what: all FAPs zero leave the mesh bit-exact

  - id: translation_moves_feature_point
    check: translation
    what: each translation FAP alone moves its feature point by value x FAPU along its axis, over its working range as far as its rules are exact
    working_range: 1                 # the values: the working range's ends, the corpus's furthest values and
                                     # half of each (framework/data/working_ranges.yaml), those within the rules'
                                     # exact range (working_range_exact reports where it ends short); the figure
                                     # names the values the decoder's contacts stop (the lips or lids meet)
    tolerance: 1.0e-3                # FAPU, along the axis
    surface_tolerance: 0.05          # surface-following movements: distance from the neutral surface, of the displacement,
    surface_edge_fraction: 0.25      # or of the mean edge at the point (the movement smooths over that), the larger

  - id: working_range_exact
    check: working_range_exact
    what: every FAP's rules are exact over its whole working range (their fold certificate covers it)
    known_open: "issue 12: where the reach cannot carry the weights far enough, the certificate holds a FAP inside its working range (on the built-in heads the lids' opening, the brows lowered, the jaw, some lip and cheek FAPs, the head lowered, the tongue's roll; fae conformance lists each)"

  - id: rotation_is_exact
    check: rotation
    what: each rotation FAP turns its part by exactly value x 1e-5 rad about its pivot
    values: [-0.5, -0.1, 0.1, 0.5]   # as above, within the exact range
    min_exact_range: 0.025
    tolerance: 1.0e-6                # rad

  - id: outside_domain_stays
    check: outside_domain
    what: vertices outside a FAP's domain (the bodies it carries, and the skin its reach took on within its region) stay put, bit-exact
    values: [-0.5, 0.5]

  - id: working_range_sweep
    check: sweep
    what: every FAP alone across its working range keeps the face sound
    known_open_calibrated: "issue 12: on quad calibrated to extreme the outer lower lip raised alone (raise_b_lip_lm_o at 930) meets the upper lip, where lip contact's correction folds a face the rule alone leaves sound, and the fold guard draws the FAP back, which the sweep counts against a FAP alone"
    working_range: 1
    steps: 17
    strain: 4.0
    lips_tolerance: 0.02
    eyelid_tolerance: 0.01

  - id: full_range_sweep
    check: sweep
    known_open_calibrated: "issue 12: as working_range_sweep (raise_b_lip_lm_o at 930 on quad calibrated to extreme, lip contact)"
    what: every FAP alone across its full default range keeps the face sound
    steps: 9                         # values from -range to +range (0..range for unidirectional FAPs)
    strain: 4.0                      # the bound on edge strain: |length / neutral length - 1|
    lips_tolerance: 0.02             # MNS0: how far the inner lip contours may cross
    eyelid_tolerance: 0.01           # of the eyeball radius

  - id: corpus_files
    check: corpus
    what: every frame of every corpus file decodes soundly (symmetry fill-in on)
    strain: 4.0
    lips_tolerance: 0.02
    eyelid_tolerance: 0.01

  - id: mirror_symmetry
    check: mirror
    what: a left FAP on the mirrored model equals the mirrored right FAP
    working_range: 1
    values: [-0.5, 0.5]              # of the working range's end on that side
    tolerance: 1.0e-3                # FAPU

  - id: masked_faps_hold
    check: hold
    what: FAPs masked out keep their last value

  - id: viseme_blend
    check: viseme_blend
    what: FAP 1 blends two visemes as v1 * blend/63 + v2 * (1 - blend/63)
    tolerance: 1.0e-9

  - id: expression_blend
    check: expression_blend
    what: FAP 2 adds two expressions as e1 * intensity1/63 + e2 * intensity2/63
    tolerance: 1.0e-9

  - id: expressions_and_visemes_full
    check: high_level_full
    what: each expression (1..6) and each viseme (1..14) alone at intensity 63 keeps the face sound; each viseme's values are delivered (the least fraction of each kind is reported)
    viseme_delivered: 0.95           # the least fraction of a viseme's value the rules run with (after the joint
                                     # limits and the fold guard); the expressions' is reported (docs/decode.md)
    strain: 4.0
    lips_tolerance: 0.02
    eyelid_tolerance: 0.01
