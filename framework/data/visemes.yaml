# FAE's viseme table: for each MPEG-4 viseme (FAP 1, codes 1..14; 0 is "none"), the low-level
# FAPs that make its mouth shape on a face at neutral, in FAPU (MNS for vertical lip and jaw
# motion, MW for lip width and tongue sideways/thrust). FAP 1 blends two of them:
#   viseme = v1 * blend/63 + v2 * (1 - blend/63)
# and low-level FAPs sent in the same frame add on top. Signs follow the FAP table: open_jaw
# (3) and lower_t_midlip (4, 51) and lower_t_lip_lm/rm (8, 9, 55, 56) move down, raise_b_midlip
# (5, 52) and raise_b_lip_lm/rm (10, 11, 57, 58) up, stretch (6, 7, 53, 54) outward, push (16,
# 17) forward, the tongue (44, 45, 46) up and forward. These are FAE's own figures, after the
# phonetics of each viseme's phonemes (commented per viseme), sized so that the values sent
# together stay within what the rules deliver together on the built-in heads and quad with every
# weighting, and on those heads calibrated to the built-in targets: their joint limits and the fold
# guard draw none back (docs/decode.md; the Simple suite's expressions_and_visemes_full case checks
# it, and the calibration suite runs it on calibrated heads).
fae_visemes: 1
visemes:
  # lips pressed together (bilabial stops and nasal); the lips pushed a little forward
  1:  {name: PP, phonemes: "p b m", faps: {3: 0, 4: 60, 5: 60, 51: 50, 52: 50, 16: 40, 17: 40}}
  # the lower lip raised against the upper teeth and drawn back under them; the jaw nearly closed
  2:  {name: FF, phonemes: "f v", faps: {3: 120, 4: -90, 51: -90, 5: 120, 52: 60, 16: -120}}
  # the tongue tip forward between the teeth; jaw a little open, the lower lip down off it
  3:  {name: TH, phonemes: "T D", faps: {3: 230, 4: -60, 51: -60, 5: -100, 52: -100, 45: 235, 44: 35}}
  # the tongue tip raised to the ridge behind the upper teeth; jaw a little open
  4:  {name: DD, phonemes: "t d", faps: {3: 205, 4: -50, 51: -50, 5: -80, 52: -80, 44: 220, 45: 65}}
  # the back of the tongue raised to the soft palate; jaw open more than for DD
  5:  {name: kk, phonemes: "k g", faps: {3: 300, 4: -40, 51: -40, 5: -80, 52: -80, 46: 260}}
  # the lips pushed forward and rounded, the teeth nearly together
  6:  {name: CH, phonemes: "tS dZ S", faps: {3: 180, 16: 185, 17: 195, 6: -55, 7: -55, 53: -55, 54: -55, 4: -80, 51: -80, 5: -60, 52: -60}}
  # the teeth nearly together, the lips a little spread
  7:  {name: SS, phonemes: "s z", faps: {3: 90, 6: 120, 7: 120, 53: 120, 54: 120, 4: -70, 51: -70, 5: -50, 52: -50}}
  # the tongue tip raised to the ridge; jaw a little open
  8:  {name: nn, phonemes: "n l", faps: {3: 250, 4: -40, 51: -40, 5: -80, 52: -80, 44: 280}}
  # the lips slightly rounded and pushed forward
  9:  {name: RR, phonemes: "r", faps: {3: 220, 16: 180, 17: 180, 6: -60, 7: -60, 53: -60, 54: -60}}
  # open back vowel: the jaw wide open, the lips relaxed and apart
  10: {name: aa, phonemes: "A:", faps: {3: 700, 4: -150, 51: -150, 5: -120, 52: -120, 8: -60, 9: -60, 55: -60, 56: -60, 6: 30, 7: 30, 53: 30, 54: 30}}
  # open-mid front vowel: the jaw half open, the lips spread
  11: {name: E, phonemes: "e", faps: {3: 340, 4: -120, 51: -120, 5: -150, 52: -150, 10: -100, 11: -100, 57: -100, 58: -100, 6: 100, 7: 100, 53: 100, 54: 100}}
  # close front vowel: the jaw a little open, the lips spread, the corners up a little
  12: {name: ih, phonemes: "I", faps: {3: 230, 4: -100, 51: -100, 5: -100, 52: -100, 6: 100, 7: 100, 53: 115, 54: 115, 12: 55, 13: 55, 59: 55, 60: 55}}
  # open back rounded vowel: the jaw open, the lips rounded and forward
  13: {name: oh, phonemes: "Q", faps: {3: 560, 4: -80, 51: -80, 5: -120, 52: -120, 6: -80, 7: -80, 53: -80, 54: -80, 16: 150, 17: 150}}
  # close back rounded vowel: the lips rounded and pushed forward round a small opening
  14: {name: ou, phonemes: "U", faps: {3: 240, 6: -75, 7: -75, 53: -70, 54: -70, 16: 155, 17: 165, 4: -40, 51: -40}}
