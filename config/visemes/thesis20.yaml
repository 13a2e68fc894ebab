# The thesis's own 20-viseme map.
name: thesis20
source: >-
  vtu-thesis-2015 (The Use of 3D Viseme Transition Units for Improved Speech Animation, 2015),
  section 4.1.4 "Viseme Mapping and Capture Script", Table 4.2 "Phoneme-to-Viseme map",
  transcribed row by row (phones, examples); the HH rule is from the paragraph before the table.
silence: 0
silence_phones: ["", sil, sp, spn, pau]
# HH is not in Table 4.2: "the consonant h is largely silent and takes on the viseme of whatever
# vowel follows it". HH: next = HH takes the viseme of the phone after it (silence at the end).
assimilate: {HH: next}
visemes:
  0: {label: neutral, phones: [], examples: []}
  1: {label: ae, phones: [AE, AX, AH], examples: [bat, about, but]}
  2: {label: aa, phones: [AA, AO], examples: [bob]}
  3: {label: ey, phones: [EY, EH], examples: [bait, bet]}
  4: {label: er, phones: [ER], examples: [bird]}
  5: {label: y, phones: [Y, IY, IH, IX], examples: [you, beat, bit]}
  6: {label: w, phones: [W, UW], examples: [won, boot]}
  7: {label: ow, phones: [OW, UH], examples: [boat, book]}
  8: {label: aw, phones: [AW], examples: [down]}
  9: {label: oy, phones: [OY], examples: [boy]}
  10: {label: ay, phones: [AY], examples: [bite]}
  11: {label: r, phones: [R], examples: [rat]}
  12: {label: l, phones: [L], examples: [lot]}
  13: {label: s, phones: [S, Z], examples: [sit]}
  14: {label: sh, phones: [SH, CH, JH, ZH], examples: [shut, church, jump]}
  15: {label: th, phones: [TH, DH], examples: [thick, that]}
  16: {label: f, phones: [F, V], examples: [fog, vat]}
  17: {label: d, phones: [D, T, N], examples: [fig, top, nod]}
  18: {label: k, phones: [K, G, NG], examples: [cat, got, sing]}
  19: {label: p, phones: [P, B, M], examples: [pot, bet, mom]}
# Visemes 1-10 are the vowel groups of the capture script (Table 4.3 records each of them in
# consonant-vowel-consonant words). 5 and 6 also hold the glides Y and W, so some transitions
# into them are consonant-like and were recorded ("tha-oo", "fa-ee", "wow why yes").
vowel_visemes: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
notes: >-
  Derived in the thesis from Microsoft's 22-viseme SAPI map by merging ao into aa (viseme 2) and
  dropping h. Table 4.2 lists "ow, uh" in 7 (the SAPI 5 reference has uh with ey/eh); kept as the
  thesis has it. AX and IX are not in CMUdict's 39-phone set but are kept as in the table. The
  examples are the table's, including "Fig" for d/t/n (17), which is the table's own slip.
