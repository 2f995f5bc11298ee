# FAE's expression table: for each MPEG-4 expression (FAP 2, codes 1..6; 0 is neutral), the
# low-level FAPs of its full-intensity face, in FAPU. FAP 2 blends two of them:
#   expression = e1 * intensity1/63 + e2 * intensity2/63
# and low-level FAPs sent in the same frame add on top. Signs follow the FAP table: brows
# (31..36) up, squeeze (37, 38) toward the middle, upper lids (19, 20) down, lower lids (21,
# 22) up, lip corners (12, 13, 59, 60) up, stretch (6, 7, 53, 54) outward, cheeks (41, 42) up.
# These are FAE's own figures, after the standard's descriptions of the six (quoted per
# expression), sized so that FAPs sent together stay within what the rules deliver together (their
# joint limits draw back little): docs/decode.md.
fae_expressions: 1
expressions:
  1:
    name: joy  # brows relaxed; mouth open, its corners pulled back toward the ears
    faps: {3: 250, 4: -100, 51: -100, 6: 120, 7: 120, 53: 200, 54: 200, 12: 220, 13: 220, 59: 160, 60: 160,
           41: 280, 42: 280, 21: 300, 22: 300, 33: 40, 34: 40}
  2:
    name: sadness  # inner brows bent upward; eyes slightly closed; mouth relaxed
    faps: {31: 300, 32: 300, 33: 60, 34: 60, 35: -150, 36: -150, 37: 60, 38: 60, 19: 300, 20: 300,
           12: -200, 13: -200, 59: -200, 60: -200, 5: 80, 52: 80, 18: 140}
  3:
    name: anger  # inner brows pulled down and together; eyes wide open; lips pressed
    faps: {31: -320, 32: -320, 33: -200, 34: -200, 35: -40, 36: -40, 37: 40, 38: 40, 19: -200, 20: -200,
           21: 150, 22: 150, 4: 80, 51: 80, 5: 120, 52: 120, 12: -60, 13: -60, 61: 120, 62: 120}
  4:
    name: fear  # brows raised and pulled together; inner brows bent upward; eyes tense and alert
    faps: {31: 300, 32: 300, 33: 250, 34: 250, 35: 120, 36: 120, 37: 70, 38: 70, 19: -300, 20: -300,
           21: 100, 22: 100, 3: 300, 6: 200, 7: 200, 53: 200, 54: 200, 12: -80, 13: -80, 59: -80, 60: -80}
  5:
    name: disgust  # brows and lids relaxed; upper lip raised and curled, often asymmetric
    faps: {4: -260, 51: -260, 8: -230, 9: -150, 55: -230, 56: -150, 63: 140, 61: 110, 62: 110,
           31: -140, 32: -140, 33: -100, 34: -100, 21: 260, 22: 260, 12: -40, 13: -120, 59: -40, 60: -120, 5: -80, 52: -80}
  6:
    name: surprise  # brows raised; upper lids wide open, lower lids relaxed; jaw open
    faps: {31: 360, 32: 360, 33: 380, 34: 380, 35: 320, 36: 320, 19: -300, 20: -300, 21: -60, 22: -60,
           3: 900, 4: -80, 51: -80}
