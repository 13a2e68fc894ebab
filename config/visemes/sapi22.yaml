# Microsoft Speech API 5 viseme map (SPVISEMES, 22 visemes).
name: sapi22
source: >-
  vtu-thesis-2015 Appendix A.3 "Microsoft Speech API Viseme Map" (Table A-2), cross-checked with
  /work/shared/reference/viseme_maps_public.json "sapi5_SPVISEMES" (Microsoft SAPI 5.4
  SPVISEMES, learn.microsoft.com ee431873); where they disagree the Microsoft reference wins.
silence: 0
silence_phones: ["", sil, sp, spn, pau]
visemes:
  0: {label: silence, phones: [], examples: []}
  1: {label: ae, phones: [AE, AX, AH], examples: [bat, about, but]}
  2: {label: aa, phones: [AA], examples: [bob]}
  3: {label: ao, phones: [AO], examples: [bought]}
  4: {label: ey, phones: [EY, EH, UH], examples: [bait, bet, book]}
  5: {label: er, phones: [ER], examples: [bird]}
  6: {label: y, phones: [Y, IY, IH, IX], examples: [you, beat, bit]}
  7: {label: w, phones: [W, UW], examples: [won, boot]}
  8: {label: ow, phones: [OW], examples: [boat]}
  9: {label: aw, phones: [AW], examples: [down]}
  10: {label: oy, phones: [OY], examples: [boy]}
  11: {label: ay, phones: [AY], examples: [bite]}
  12: {label: h, phones: [HH], examples: [hot]}
  13: {label: r, phones: [R], examples: [rat]}
  14: {label: l, phones: [L], examples: [lot]}
  15: {label: s, phones: [S, Z], examples: [sit]}
  16: {label: sh, phones: [SH, CH, JH, ZH], examples: [shut, church, jump, measure]}
  17: {label: th, phones: [TH, DH], examples: [thick, that]}
  18: {label: f, phones: [F, V], examples: [fog, vat]}
  19: {label: d, phones: [D, T, N], examples: [fig, top, nod]}
  20: {label: k, phones: [K, G, NG], examples: [cat, got, sing]}
  21: {label: p, phones: [P, B, M], examples: [pot, bet, mom]}
vowel_visemes: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
notes: >-
  The only disagreement between the thesis's Table A-2 and Microsoft's SPVISEMES is UH: the thesis
  lists "ow uh" under 8, Microsoft lists uh with ey/eh under 4 (SP_VISEME_4) and ow alone under 8;
  Microsoft's is followed here. The thesis's text says "23 visemes" but its table, like
  Microsoft's, has 22 (0-21). The thesis writes hh where Microsoft writes h (same phone, viseme 12).
  SAPI phones are lower-case ARPAbet-like; they are upper-cased here. 6 and 7 hold the glides Y and
  W as well as vowels.
