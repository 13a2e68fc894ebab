# Bozkurt et al. (2007) 16-viseme map.
name: bozkurt16
source: >-
  vtu-thesis-2015 Appendix A.2 "Bozkurt et al. 2007", Table A-1 "Phoneme-to-viseme map by Bozkurt
  et al [16]" (Bozkurt, Erdem, Erzin, Erdem, Ozkan, Proc. Signal Proc. and Communications
  Applications 2007), transcribed row by row.
silence: 1
silence_phones: ["", sil, sp, spn, pau]
visemes:
  1: {label: pau, phones: [], examples: []}
  2: {label: ay, phones: [AY, AH], examples: [but]}
  3: {label: ey, phones: [EY, EH, AE], examples: [bait, bet, bat]}
  4: {label: er, phones: [ER], examples: [bird]}
  5: {label: iy, phones: [IX, IY, IH, AX, AXR, Y], examples: [debit, beet, bit, about, butter, yacht]}
  6: {label: uw, phones: [UW, UH, W], examples: [boot, book, way]}
  7: {label: aa, phones: [AO, AA, OY, OW], examples: [bought, bott, boy, boat]}
  8: {label: aw, phones: [AW], examples: [bout]}
  9: {label: k, phones: [G, HH, K, NG], examples: [gay, hay, key, sing]}
  10: {label: r, phones: [R], examples: [ray]}
  11: {label: d, phones: [L, D, N, EN, EL, T], examples: [lay, day, noon, button, bottle, tea]}
  12: {label: s, phones: [S, Z], examples: [sea, zone]}
  13: {label: sh, phones: [CH, SH, JH, ZH], examples: [choke, she, joke, azure]}
  14: {label: th, phones: [TH, DH], examples: [thin, then]}
  15: {label: f, phones: [F, V], examples: [fin, van]}
  16: {label: p, phones: [M, EM, B, P], examples: [mom, bottom, bee, pea]}
vowel_visemes: [2, 3, 4, 5, 6, 7, 8]
notes: >-
  Ids are Bozkurt's, 1-16, with 1 = pau (silence); there is no 0. The table gives only "but" as
  the example of viseme 2 (ay, ah). Labels are the first or most typical phone of each row, lower
  case. AXR (butter), EN (button), EL (bottle) and EM (bottom) are TIMIT-style phones outside
  CMUdict's 39; they are kept as the table has them. 5 and 6 hold the glides Y and W as well as
  vowels; HH is a consonant here (with k/g/ng), not assimilated.
