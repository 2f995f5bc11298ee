# FAE's expression table: for each MPEG-4 expression (FAP 2, codes 1..6; 0 is neutral), the
# low-level FAPs of its full-intensity face, in FAPU. FAP 2 blends two of them:
#   expression = e1 * intensity1/63 + e2 * intensity2/63
# and low-level FAPs sent in the same frame add on top. Signs follow the FAP table: brows
# (31..36) up, squeeze (37, 38) toward the middle, upper lids (19, 20) down, lower lids (21,
# 22) up, lip corners (12, 13, 59, 60) up, stretch (6, 7, 53, 54) outward, cheeks (41, 42) up.
# These are FAE's own figures (docs/decode.md).
fae_expressions: 1
expressions:
  1:
    name: joy
    faps: {12: 300, 13: 300, 59: 300, 60: 300, 6: 170, 7: 170, 53: 170, 54: 170, 41: 260, 42: 260,
           21: 300, 22: 300, 3: 220, 4: -90, 51: -90, 31: 40, 32: 40, 33: 60, 34: 60}
  2:
    name: sadness
    faps: {31: 260, 32: 260, 33: 40, 34: 40, 35: -160, 36: -160, 37: 90, 38: 90, 19: 300, 20: 300,
           12: -260, 13: -260, 59: -260, 60: -260, 5: 110, 52: 80, 18: 140}
  3:
    name: anger
    faps: {31: -280, 32: -280, 33: -220, 34: -220, 35: -120, 36: -120, 37: 260, 38: 260, 19: -160, 20: -160,
           21: 220, 22: 220, 4: 60, 51: 60, 5: 80, 52: 80, 6: -50, 7: -50, 61: 160, 62: 160, 12: -80, 13: -80}
  4:
    name: fear
    faps: {31: 340, 32: 340, 33: 240, 34: 240, 35: 140, 36: 140, 37: 180, 38: 180, 19: -260, 20: -260,
           3: 360, 6: 260, 7: 260, 53: 260, 54: 260, 12: -110, 13: -110, 59: -110, 60: -110}
  5:
    name: disgust
    faps: {4: -260, 51: -260, 8: -230, 9: -150, 55: -230, 56: -150, 63: 140, 61: 110, 62: 110,
           31: -140, 32: -140, 33: -100, 34: -100, 21: 260, 22: 260, 12: -40, 13: -120, 59: -40, 60: -120, 5: -80, 52: -80}
  6:
    name: surprise
    faps: {31: 360, 32: 360, 33: 380, 34: 380, 35: 320, 36: 320, 19: -300, 20: -300, 21: -60, 22: -60,
           3: 900, 4: -80, 51: -80}
