# Meta (Oculus) OVRLipSync 15 visemes.
name: meta_ovr15
source: >-
  /work/shared/reference/viseme_maps_public.json "meta_ovr_lipsync_15" (Meta "Oculus Lipsync
  Viseme Reference", developers.meta.com/horizon/documentation/unity/audio-ovrlipsync-viseme-reference/;
  same order as OpenXR XrFaceTrackingVisemeMETA 0..14). Ids and labels are the reference's order;
  the reference's phoneme column is examples only, so the ARPAbet assignment is ours (see notes).
silence: 0
silence_phones: ["", sil, sp, spn, pau]
assimilate: {HH: next}
visemes:
  0: {label: sil, phones: [], examples: []}
  1: {label: PP, phones: [P, B, M], examples: [put, bat, mat]}
  2: {label: FF, phones: [F, V], examples: [fat, vat]}
  3: {label: TH, phones: [TH, DH], examples: [think, that]}
  4: {label: DD, phones: [T, D], examples: [tip, doll]}
  5: {label: kk, phones: [K, G, NG], examples: [call, gas]}
  6: {label: CH, phones: [CH, JH, SH, ZH], examples: [chair, join, she]}
  7: {label: SS, phones: [S, Z], examples: [sir, zeal]}
  8: {label: nn, phones: [N, L], examples: [lot, not]}
  9: {label: RR, phones: [R, ER], examples: [red]}
  10: {label: aa, phones: [AA, AE, AH, AX, AY, AW], examples: [car]}
  11: {label: E, phones: [EH, EY], examples: [bed]}
  12: {label: ih, phones: [IH, IY, IX, Y], examples: [tip]}
  13: {label: oh, phones: [OW, OY, AO], examples: [toe]}
  14: {label: ou, phones: [UW, UH, W], examples: [book]}
vowel_visemes: [10, 11, 12, 13, 14]
notes: >-
  Meta lists example phonemes only; every ARPAbet phone was assigned by its lip shape. Listed by
  the reference: P B M -> PP, F V -> FF, TH DH -> TH, T D -> DD, K G -> kk, CH JH SH -> CH, S Z -> SS,
  N L -> nn, R -> RR. Our choices: ZH -> CH (postalveolar like SH); NG -> kk (velar like K G, not
  nn); ER -> RR (r-coloured vowel, with the lip protrusion of R rather than the spread E); open
  vowels AA AE AH AX and the diphthongs AY AW, which open from an [a] onset, -> aa; EH EY -> E;
  IH IY IX and the glide Y -> ih; rounded mid vowels OW OY AO -> oh (AO is rounded, not the
  unrounded aa of "car"); UW UH and the glide W -> ou ("book"). HH has no lip shape of its own and
  takes the viseme of the next phone, as in thesis20. AX and IX are outside CMUdict's 39 and are
  mapped like AH and IH. RR (ER) holds a vowel but is not counted as a vowel viseme.
