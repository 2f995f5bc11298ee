# FAE's viseme table: for each MPEG-4 viseme (FAP 1, codes 1..14; 0 is "none"), the low-level
# FAPs that make its mouth shape on a face at neutral, in FAPU (MNS for vertical lip and jaw
# motion, MW for lip width and tongue sideways/thrust). FAP 1 blends two of them:
#   viseme = v1 * blend/63 + v2 * (1 - blend/63)
# and low-level FAPs sent in the same frame add on top. Signs follow the FAP table: open_jaw
# (3) and lower_t_midlip (4, 51) move down, raise_b_midlip (5, 52) up, stretch (6, 7, 53, 54)
# outward, push (16, 17) forward. These are FAE's own figures (docs/decode.md).
fae_visemes: 1
visemes:
  1:  {name: PP, phonemes: "p b m", faps: {3: 0, 4: 60, 5: 60, 51: 50, 52: 50, 16: 40, 17: 40}}
  2:  {name: FF, phonemes: "f v", faps: {3: 120, 4: -90, 51: -90, 5: 120, 52: 60, 16: -120}}
  3:  {name: TH, phonemes: "T D", faps: {3: 240, 4: -60, 51: -60, 45: 260, 44: 40}}
  4:  {name: DD, phonemes: "t d", faps: {3: 220, 4: -50, 51: -50, 44: 320, 45: 80}}
  5:  {name: kk, phonemes: "k g", faps: {3: 300, 4: -40, 51: -40, 46: 260}}
  6:  {name: CH, phonemes: "tS dZ S", faps: {3: 200, 16: 260, 17: 260, 6: -90, 7: -90, 53: -90, 54: -90, 4: -80, 51: -80, 5: -60, 52: -60}}
  7:  {name: SS, phonemes: "s z", faps: {3: 90, 6: 120, 7: 120, 53: 120, 54: 120, 4: -70, 51: -70, 5: -50, 52: -50}}
  8:  {name: nn, phonemes: "n l", faps: {3: 250, 4: -40, 51: -40, 44: 280}}
  9:  {name: RR, phonemes: "r", faps: {3: 220, 16: 180, 17: 180, 6: -60, 7: -60, 53: -60, 54: -60}}
  10: {name: aa, phonemes: "A:", faps: {3: 1100, 4: -110, 51: -110, 6: 40, 7: 40, 53: 40, 54: 40}}
  11: {name: E, phonemes: "e", faps: {3: 600, 4: -90, 51: -90, 6: 170, 7: 170, 53: 170, 54: 170}}
  12: {name: ih, phonemes: "I", faps: {3: 380, 4: -80, 51: -80, 6: 230, 7: 230, 53: 230, 54: 230, 12: 60, 13: 60, 59: 60, 60: 60}}
  13: {name: oh, phonemes: "Q", faps: {3: 800, 6: -170, 7: -170, 53: -170, 54: -170, 16: 200, 17: 200}}
  14: {name: ou, phonemes: "U", faps: {3: 420, 6: -280, 7: -280, 53: -280, 54: -280, 16: 360, 17: 360, 4: -40, 51: -40}}
