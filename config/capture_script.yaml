# The capture script: every entry of the thesis's Table 4.3, one take per entry.
source: >-
  vtu-thesis-2015, section 4.1.4 "Viseme Mapping and Capture Script", Table 4.3 "Capture script for
  viseme transitions" (two-column layout: each row holds one entry of the left group and one of
  the right group, e.g. "Viseme 1 ... back | Viseme 2 ... bock"), transcribed in full: 175 entries.
notes: |-
  Counts: visemes 1-10 have 12 entries each, plus "wow why yes" listed under viseme 6 (121); the
  consonant groups 11-19 have 10, 9, 8, 7, 6, 5, 4, 3, 2 entries (54). Total 175.
  Groups 1-10 are consonant + vowel + consonant words: onsets b k r t ch s w th f y h l and codas
  k b t r z sh th -oo -ee v l and none, so each vowel viseme is recorded next to every consonant
  viseme and neutral. Groups 11-19 are carrier phrases "X C Y" spoken without a pause, recording
  consonant-consonant transitions; the last phone of X and the first of Y run through the
  consonant visemes of the later groups and the glides (see = IY, ew = Y UW, we/yes = W/Y).
  One take per entry; the participant returns to neutral after each entry, and multi-word entries
  are one continuous take. Take ids: v<group, 2 digits>_<text lower-cased, non-alphanumerics -> _>
  (suffix _2, _3 if an id repeats; none does).
  phones: ARPAbet (CMUdict's 39), no stress digits, words separated by "|" items (hyphenated
  nonsense words such as "tha-oo" are one word). phones_source: cmudict = every word is CMUdict's
  pronunciation; hand = at least one word is ours ("ew" Y UW, "shush" SH AH SH and "thath" TH AE TH
  in the carriers; the vowel-group words CMUdict lacks).
  Rule used: for a vowel-group word we wrote the pronunciation the table's pattern intends (onset +
  the group's vowel + coda); if CMUdict has the word and one of its pronunciations (the first such)
  gives the same thesis20 viseme sequence, that pronunciation is used (e.g. tor = T AO R, AO being
  viseme 2 like AA; teer = T IH R, IH in 5 like IY), else ours (e.g. tar, tore, mook, tire, withe,
  leah). Carrier words use CMUdict's first pronunciation. "th" is DH in the "tha-oo" family and
  "-the" endings, TH elsewhere: TH and DH share a viseme in every map, so this never matters.
  Entries where the table itself is doubtful carry a note: v06_foeey, v09_wothe (a repeat of
  viseme 7's "wothe", read as W OY DH), v18_um_kong_we; and v04_tir, v04_thir, v04_lirh realise
  ER alone (no separate R), as CMUdict spells r-coloured vowels.
entries:
  # Viseme 1: ae in "bat"
  - take: v01_back
    viseme: 1
    text: "back"
    phones: [B, AE, K]
    phones_source: cmudict
  - take: v01_cab
    viseme: 1
    text: "cab"
    phones: [K, AE, B]
    phones_source: cmudict
  - take: v01_rat
    viseme: 1
    text: "rat"
    phones: [R, AE, T]
    phones_source: cmudict
  - take: v01_tar
    viseme: 1
    text: "tar"
    phones: [T, AE, R]
    phones_source: hand
    note: "CMUdict has T AA R (viseme 2); the table lists it under viseme 1, so T AE R."
  - take: v01_chaz
    viseme: 1
    text: "chaz"
    phones: [CH, AE, Z]
    phones_source: cmudict
  - take: v01_sash
    viseme: 1
    text: "sash"
    phones: [S, AE, SH]
    phones_source: cmudict
  - take: v01_wath
    viseme: 1
    text: "wath"
    phones: [W, AE, TH]
    phones_source: hand
  - take: v01_tha_oo
    viseme: 1
    text: "tha-oo"
    phones: [DH, AE, UW]
    phones_source: hand
  - take: v01_fa_ee
    viseme: 1
    text: "fa-ee"
    phones: [F, AE, IY]
    phones_source: hand
  - take: v01_yav
    viseme: 1
    text: "yav"
    phones: [Y, AE, V]
    phones_source: hand
  - take: v01_hal
    viseme: 1
    text: "hal"
    phones: [HH, AE, L]
    phones_source: cmudict
  - take: v01_lah
    viseme: 1
    text: "lah"
    phones: [L, AE]
    phones_source: hand
    note: "not in CMUdict; L AE (under viseme 1, its twin 'loh' is under 2)."
  # Viseme 2: aa as in "bob"
  - take: v02_bock
    viseme: 2
    text: "bock"
    phones: [B, AA, K]
    phones_source: cmudict
  - take: v02_cob
    viseme: 2
    text: "cob"
    phones: [K, AA, B]
    phones_source: cmudict
  - take: v02_rot
    viseme: 2
    text: "rot"
    phones: [R, AA, T]
    phones_source: cmudict
  - take: v02_tor
    viseme: 2
    text: "tor"
    phones: [T, AO, R]
    phones_source: cmudict
  - take: v02_choz
    viseme: 2
    text: "choz"
    phones: [CH, AA, Z]
    phones_source: hand
  - take: v02_sosh
    viseme: 2
    text: "sosh"
    phones: [S, AA, SH]
    phones_source: hand
  - take: v02_woth
    viseme: 2
    text: "woth"
    phones: [W, AA, TH]
    phones_source: hand
  - take: v02_tho_oo
    viseme: 2
    text: "tho-oo"
    phones: [DH, AA, UW]
    phones_source: hand
  - take: v02_fo_ee
    viseme: 2
    text: "fo-ee"
    phones: [F, AA, IY]
    phones_source: hand
  - take: v02_yoff
    viseme: 2
    text: "yoff"
    phones: [Y, AA, F]
    phones_source: hand
  - take: v02_hol
    viseme: 2
    text: "hol"
    phones: [HH, AA, L]
    phones_source: hand
  - take: v02_loh
    viseme: 2
    text: "loh"
    phones: [L, AA]
    phones_source: hand
    note: "CMUdict has L OW (viseme 7); the table lists it under viseme 2, so L AA."
  # Viseme 3: ey as in "bait"
  - take: v03_bake
    viseme: 3
    text: "bake"
    phones: [B, EY, K]
    phones_source: cmudict
  - take: v03_kabe
    viseme: 3
    text: "kabe"
    phones: [K, EY, B]
    phones_source: hand
  - take: v03_rate
    viseme: 3
    text: "rate"
    phones: [R, EY, T]
    phones_source: cmudict
  - take: v03_tare
    viseme: 3
    text: "tare"
    phones: [T, EY, R]
    phones_source: hand
  - take: v03_chaze
    viseme: 3
    text: "chaze"
    phones: [CH, EY, Z]
    phones_source: hand
  - take: v03_sashe
    viseme: 3
    text: "sashe"
    phones: [S, EY, SH]
    phones_source: hand
  - take: v03_wathe
    viseme: 3
    text: "wathe"
    phones: [W, EY, DH]
    phones_source: hand
  - take: v03_thay_oo
    viseme: 3
    text: "thay-oo"
    phones: [DH, EY, UW]
    phones_source: hand
  - take: v03_fay_ee
    viseme: 3
    text: "fay-ee"
    phones: [F, EY, IY]
    phones_source: hand
  - take: v03_yave
    viseme: 3
    text: "yave"
    phones: [Y, EY, V]
    phones_source: hand
  - take: v03_hale
    viseme: 3
    text: "hale"
    phones: [HH, EY, L]
    phones_source: cmudict
  - take: v03_lay
    viseme: 3
    text: "lay"
    phones: [L, EY]
    phones_source: cmudict
  # Viseme 4: er as in "bird"
  - take: v04_birk
    viseme: 4
    text: "birk"
    phones: [B, ER, K]
    phones_source: cmudict
  - take: v04_kirb
    viseme: 4
    text: "kirb"
    phones: [K, ER, B]
    phones_source: hand
  - take: v04_rirt
    viseme: 4
    text: "rirt"
    phones: [R, ER, T]
    phones_source: hand
  - take: v04_tir
    viseme: 4
    text: "tir"
    phones: [T, ER]
    phones_source: hand
    note: "T ER: ER already carries the r colour (as CMUdict spells 'stir' S T ER), so this entry realises 17->4->0, not 4->11."
  - take: v04_chirz
    viseme: 4
    text: "chirz"
    phones: [CH, ER, Z]
    phones_source: hand
  - take: v04_search
    viseme: 4
    text: "search"
    phones: [S, ER, CH]
    phones_source: cmudict
  - take: v04_wirth
    viseme: 4
    text: "wirth"
    phones: [W, ER, TH]
    phones_source: cmudict
  - take: v04_thir
    viseme: 4
    text: "thir"
    phones: [TH, ER]
    phones_source: hand
  - take: v04_firry
    viseme: 4
    text: "firry"
    phones: [F, ER, IY]
    phones_source: hand
  - take: v04_yirf
    viseme: 4
    text: "yirf"
    phones: [Y, ER, F]
    phones_source: hand
  - take: v04_hirl
    viseme: 4
    text: "hirl"
    phones: [HH, ER, L]
    phones_source: hand
  - take: v04_lirh
    viseme: 4
    text: "lirh"
    phones: [L, ER]
    phones_source: hand
  # Viseme 5: y as in "beat" or as the "y" consonant
  - take: v05_beak
    viseme: 5
    text: "beak"
    phones: [B, IY, K]
    phones_source: cmudict
  - take: v05_keep
    viseme: 5
    text: "keep"
    phones: [K, IY, P]
    phones_source: cmudict
  - take: v05_reet
    viseme: 5
    text: "reet"
    phones: [R, IY, T]
    phones_source: hand
  - take: v05_teer
    viseme: 5
    text: "teer"
    phones: [T, IH, R]
    phones_source: cmudict
  - take: v05_cheese
    viseme: 5
    text: "cheese"
    phones: [CH, IY, Z]
    phones_source: cmudict
  - take: v05_seesh
    viseme: 5
    text: "seesh"
    phones: [S, IY, SH]
    phones_source: hand
  - take: v05_weath
    viseme: 5
    text: "weath"
    phones: [W, IY, TH]
    phones_source: hand
  - take: v05_thee_oo
    viseme: 5
    text: "thee-oo"
    phones: [DH, IY, UW]
    phones_source: hand
  - take: v05_yeave
    viseme: 5
    text: "yeave"
    phones: [Y, IY, V]
    phones_source: hand
  - take: v05_vee
    viseme: 5
    text: "vee"
    phones: [V, IY]
    phones_source: cmudict
  - take: v05_heal
    viseme: 5
    text: "heal"
    phones: [HH, IY, L]
    phones_source: cmudict
  - take: v05_leah
    viseme: 5
    text: "leah"
    phones: [L, IY]
    phones_source: hand
    note: "CMUdict has L IY AH (adds the vowel-vowel 5->1); the table's pattern (lah, loh, lay, ...) is L + vowel, so L IY."
  # Viseme 6: w as in "boot" or as the consonant "w"
  - take: v06_mook
    viseme: 6
    text: "mook"
    phones: [M, UW, K]
    phones_source: hand
    note: "CMUdict has M UH K (UH is viseme 7 in thesis20); listed under viseme 6, so M UW K."
  - take: v06_goom
    viseme: 6
    text: "goom"
    phones: [G, UW, M]
    phones_source: hand
  - take: v06_root
    viseme: 6
    text: "root"
    phones: [R, UW, T]
    phones_source: cmudict
  - take: v06_toor
    viseme: 6
    text: "toor"
    phones: [T, UW, R]
    phones_source: hand
  - take: v06_choose
    viseme: 6
    text: "choose"
    phones: [CH, UW, Z]
    phones_source: cmudict
  - take: v06_zooch
    viseme: 6
    text: "zooch"
    phones: [Z, UW, CH]
    phones_source: hand
  - take: v06_wooth
    viseme: 6
    text: "wooth"
    phones: [W, UW, TH]
    phones_source: hand
  - take: v06_thoo
    viseme: 6
    text: "thoo"
    phones: [TH, UW]
    phones_source: hand
  - take: v06_foeey
    viseme: 6
    text: "foeey"
    phones: [F, UW, IY]
    phones_source: hand
    note: "ambiguous spelling, read as 'fooey' F UW IY (the F + vowel + ee slot of every group); as 'foe-ey' it would be F OW IY, viseme 7."
  - take: v06_you_ve
    viseme: 6
    text: "you've"
    phones: [Y, UW, V]
    phones_source: cmudict
  - take: v06_hool
    viseme: 6
    text: "hool"
    phones: [HH, UW, L]
    phones_source: hand
  - take: v06_loo
    viseme: 6
    text: "loo"
    phones: [L, UW]
    phones_source: cmudict
  - take: v06_wow_why_yes
    viseme: 6
    text: "wow why yes"
    phones: [W, AW, "|", W, AY, "|", Y, EH, S]
    phones_source: cmudict
    note: "the extra entry in the right-hand column under viseme 6: glide transitions after diphthongs (8->6, 10->5)."
  # Viseme 7: ow as in "boat"
  - take: v07_boak
    viseme: 7
    text: "boak"
    phones: [B, OW, K]
    phones_source: cmudict
  - take: v07_koab
    viseme: 7
    text: "koab"
    phones: [K, OW, B]
    phones_source: hand
  - take: v07_wrote
    viseme: 7
    text: "wrote"
    phones: [R, OW, T]
    phones_source: cmudict
  - take: v07_tore
    viseme: 7
    text: "tore"
    phones: [T, OW, R]
    phones_source: hand
    note: "CMUdict has T AO R (viseme 2); listed under viseme 7, so T OW R."
  - take: v07_chose
    viseme: 7
    text: "chose"
    phones: [CH, OW, Z]
    phones_source: cmudict
  - take: v07_soshe
    viseme: 7
    text: "soshe"
    phones: [S, OW, SH]
    phones_source: hand
  - take: v07_wothe
    viseme: 7
    text: "wothe"
    phones: [W, OW, DH]
    phones_source: hand
  - take: v07_thoe_oo
    viseme: 7
    text: "thoe-oo"
    phones: [DH, OW, UW]
    phones_source: hand
  - take: v07_foe_ee
    viseme: 7
    text: "foe-ee"
    phones: [F, OW, IY]
    phones_source: hand
  - take: v07_yove
    viseme: 7
    text: "yove"
    phones: [Y, OW, V]
    phones_source: hand
  - take: v07_hoal
    viseme: 7
    text: "hoal"
    phones: [HH, OW, L]
    phones_source: hand
  - take: v07_low
    viseme: 7
    text: "low"
    phones: [L, OW]
    phones_source: cmudict
  # Viseme 8: aw as in "down"
  - take: v08_bowk
    viseme: 8
    text: "bowk"
    phones: [B, AW, K]
    phones_source: hand
  - take: v08_kowb
    viseme: 8
    text: "kowb"
    phones: [K, AW, B]
    phones_source: hand
  - take: v08_rowt
    viseme: 8
    text: "rowt"
    phones: [R, AW, T]
    phones_source: hand
  - take: v08_towr
    viseme: 8
    text: "towr"
    phones: [T, AW, R]
    phones_source: hand
  - take: v08_chowz
    viseme: 8
    text: "chowz"
    phones: [CH, AW, Z]
    phones_source: hand
  - take: v08_sowch
    viseme: 8
    text: "sowch"
    phones: [S, AW, CH]
    phones_source: hand
  - take: v08_wowth
    viseme: 8
    text: "wowth"
    phones: [W, AW, TH]
    phones_source: hand
  - take: v08_thow
    viseme: 8
    text: "thow"
    phones: [TH, AW]
    phones_source: hand
  - take: v08_fowy
    viseme: 8
    text: "fowy"
    phones: [F, AW, IY]
    phones_source: hand
  - take: v08_yowv
    viseme: 8
    text: "yowv"
    phones: [Y, AW, V]
    phones_source: hand
  - take: v08_howl
    viseme: 8
    text: "howl"
    phones: [HH, AW, L]
    phones_source: cmudict
  - take: v08_l_ow
    viseme: 8
    text: "l-ow"
    phones: [L, AW]
    phones_source: hand
  # Viseme 9: oy as in "boy"
  - take: v09_boy
    viseme: 9
    text: "boy"
    phones: [B, OY]
    phones_source: cmudict
  - take: v09_coy
    viseme: 9
    text: "coy"
    phones: [K, OY]
    phones_source: cmudict
  - take: v09_roy
    viseme: 9
    text: "roy"
    phones: [R, OY]
    phones_source: cmudict
  - take: v09_toy
    viseme: 9
    text: "toy"
    phones: [T, OY]
    phones_source: cmudict
  - take: v09_choy
    viseme: 9
    text: "choy"
    phones: [CH, OY]
    phones_source: cmudict
  - take: v09_soy
    viseme: 9
    text: "soy"
    phones: [S, OY]
    phones_source: cmudict
  - take: v09_wothe
    viseme: 9
    text: "wothe"
    phones: [W, OY, DH]
    phones_source: hand
    note: "the table repeats viseme 7's 'wothe' under viseme 9, most likely a copy slip for 'woythe'; pronounced W OY DH so that the entry records viseme 9 (W->OY, OY->DH) as its group intends."
  - take: v09_thoy
    viseme: 9
    text: "thoy"
    phones: [TH, OY]
    phones_source: hand
  - take: v09_foy
    viseme: 9
    text: "foy"
    phones: [F, OY]
    phones_source: cmudict
  - take: v09_yoy
    viseme: 9
    text: "yoy"
    phones: [Y, OY]
    phones_source: cmudict
  - take: v09_hoyl
    viseme: 9
    text: "hoyl"
    phones: [HH, OY, L]
    phones_source: hand
  - take: v09_loy
    viseme: 9
    text: "loy"
    phones: [L, OY]
    phones_source: cmudict
  # Viseme 10: ay as in "bite"
  - take: v10_bike
    viseme: 10
    text: "bike"
    phones: [B, AY, K]
    phones_source: cmudict
  - take: v10_kibe
    viseme: 10
    text: "kibe"
    phones: [K, AY, B]
    phones_source: hand
  - take: v10_rite
    viseme: 10
    text: "rite"
    phones: [R, AY, T]
    phones_source: cmudict
  - take: v10_tire
    viseme: 10
    text: "tire"
    phones: [T, AY, R]
    phones_source: hand
    note: "CMUdict has T AY ER (10->4); the table's slot is T + vowel + R, so T AY R (10->11)."
  - take: v10_chize
    viseme: 10
    text: "chize"
    phones: [CH, AY, Z]
    phones_source: hand
  - take: v10_siche
    viseme: 10
    text: "siche"
    phones: [S, AY, SH]
    phones_source: hand
  - take: v10_withe
    viseme: 10
    text: "withe"
    phones: [W, AY, DH]
    phones_source: hand
    note: "CMUdict has W IH TH (viseme 5); listed under viseme 10, so W AY DH."
  - take: v10_thiwe
    viseme: 10
    text: "thiwe"
    phones: [TH, AY, W]
    phones_source: hand
    note: "not in CMUdict; TH AY W (the th + vowel + oo slot, cf. 'tha-oo')."
  - take: v10_fie_ee
    viseme: 10
    text: "fie-ee"
    phones: [F, AY, IY]
    phones_source: hand
  - take: v10_yive
    viseme: 10
    text: "yive"
    phones: [Y, AY, V]
    phones_source: hand
  - take: v10_hile
    viseme: 10
    text: "hile"
    phones: [HH, AY, L]
    phones_source: cmudict
  - take: v10_lie
    viseme: 10
    text: "lie"
    phones: [L, AY]
    phones_source: cmudict
  # Viseme 11: r as in "rate"
  - take: v11_hall_roar_la
    viseme: 11
    text: "hall roar la"
    phones: [HH, AO, L, "|", R, AO, R, "|", L, AA]
    phones_source: cmudict
  - take: v11_has_roar_zeal
    viseme: 11
    text: "has roar zeal"
    phones: [HH, AE, Z, "|", R, AO, R, "|", Z, IY, L]
    phones_source: cmudict
  - take: v11_ash_roar_sha
    viseme: 11
    text: "ash roar sha"
    phones: [AE, SH, "|", R, AO, R, "|", SH, AA]
    phones_source: cmudict
  - take: v11_hath_roar_though
    viseme: 11
    text: "hath roar though"
    phones: [HH, AE, TH, "|", R, AO, R, "|", DH, OW]
    phones_source: cmudict
  - take: v11_of_roar_vo
    viseme: 11
    text: "of roar vo"
    phones: [AH, V, "|", R, AO, R, "|", V, OW]
    phones_source: cmudict
  - take: v11_dot_roar_dot
    viseme: 11
    text: "dot roar dot"
    phones: [D, AA, T, "|", R, AO, R, "|", D, AA, T]
    phones_source: cmudict
  - take: v11_oak_roar_got
    viseme: 11
    text: "oak roar got"
    phones: [OW, K, "|", R, AO, R, "|", G, AA, T]
    phones_source: cmudict
  - take: v11_um_roar_boo
    viseme: 11
    text: "um roar boo"
    phones: [AH, M, "|", R, AO, R, "|", B, UW]
    phones_source: cmudict
  - take: v11_see_roar_yes
    viseme: 11
    text: "see roar yes"
    phones: [S, IY, "|", R, AO, R, "|", Y, EH, S]
    phones_source: cmudict
  - take: v11_ew_roar_we
    viseme: 11
    text: "ew roar we"
    phones: [Y, UW, "|", R, AO, R, "|", W, IY]
    phones_source: hand
  # Viseme 12: l as in "lot"
  - take: v12_has_loll_zeal
    viseme: 12
    text: "has loll zeal"
    phones: [HH, AE, Z, "|", L, AA, L, "|", Z, IY, L]
    phones_source: cmudict
  - take: v12_ash_loll_sha
    viseme: 12
    text: "ash loll sha"
    phones: [AE, SH, "|", L, AA, L, "|", SH, AA]
    phones_source: cmudict
  - take: v12_hath_loll_though
    viseme: 12
    text: "hath loll though"
    phones: [HH, AE, TH, "|", L, AA, L, "|", DH, OW]
    phones_source: cmudict
  - take: v12_of_loll_vo
    viseme: 12
    text: "of loll vo"
    phones: [AH, V, "|", L, AA, L, "|", V, OW]
    phones_source: cmudict
  - take: v12_dot_loll_dot
    viseme: 12
    text: "dot loll dot"
    phones: [D, AA, T, "|", L, AA, L, "|", D, AA, T]
    phones_source: cmudict
  - take: v12_oak_loll_got
    viseme: 12
    text: "oak loll got"
    phones: [OW, K, "|", L, AA, L, "|", G, AA, T]
    phones_source: cmudict
  - take: v12_um_loll_boo
    viseme: 12
    text: "um loll boo"
    phones: [AH, M, "|", L, AA, L, "|", B, UW]
    phones_source: cmudict
  - take: v12_see_loll_yes
    viseme: 12
    text: "see loll yes"
    phones: [S, IY, "|", L, AA, L, "|", Y, EH, S]
    phones_source: cmudict
  - take: v12_ew_loll_we
    viseme: 12
    text: "ew loll we"
    phones: [Y, UW, "|", L, AA, L, "|", W, IY]
    phones_source: hand
  # Viseme 13: s/z as in "sit"
  - take: v13_ash_size_sha
    viseme: 13
    text: "ash size sha"
    phones: [AE, SH, "|", S, AY, Z, "|", SH, AA]
    phones_source: cmudict
  - take: v13_hath_size_though
    viseme: 13
    text: "hath size though"
    phones: [HH, AE, TH, "|", S, AY, Z, "|", DH, OW]
    phones_source: cmudict
  - take: v13_of_size_vo
    viseme: 13
    text: "of size vo"
    phones: [AH, V, "|", S, AY, Z, "|", V, OW]
    phones_source: cmudict
  - take: v13_dot_size_dot
    viseme: 13
    text: "dot size dot"
    phones: [D, AA, T, "|", S, AY, Z, "|", D, AA, T]
    phones_source: cmudict
  - take: v13_oak_size_got
    viseme: 13
    text: "oak size got"
    phones: [OW, K, "|", S, AY, Z, "|", G, AA, T]
    phones_source: cmudict
  - take: v13_um_size_boo
    viseme: 13
    text: "um size boo"
    phones: [AH, M, "|", S, AY, Z, "|", B, UW]
    phones_source: cmudict
  - take: v13_see_size_yes
    viseme: 13
    text: "see size yes"
    phones: [S, IY, "|", S, AY, Z, "|", Y, EH, S]
    phones_source: cmudict
  - take: v13_ew_size_we
    viseme: 13
    text: "ew size we"
    phones: [Y, UW, "|", S, AY, Z, "|", W, IY]
    phones_source: hand
  # Viseme 14: sh / ch / jh / zh as in "shut / church / jump / measure"
  - take: v14_hath_shush_though
    viseme: 14
    text: "hath shush though"
    phones: [HH, AE, TH, "|", SH, AH, SH, "|", DH, OW]
    phones_source: hand
  - take: v14_of_shush_vo
    viseme: 14
    text: "of shush vo"
    phones: [AH, V, "|", SH, AH, SH, "|", V, OW]
    phones_source: hand
  - take: v14_dot_shush_dot
    viseme: 14
    text: "dot shush dot"
    phones: [D, AA, T, "|", SH, AH, SH, "|", D, AA, T]
    phones_source: hand
  - take: v14_oak_shush_got
    viseme: 14
    text: "oak shush got"
    phones: [OW, K, "|", SH, AH, SH, "|", G, AA, T]
    phones_source: hand
  - take: v14_um_shush_boo
    viseme: 14
    text: "um shush boo"
    phones: [AH, M, "|", SH, AH, SH, "|", B, UW]
    phones_source: hand
  - take: v14_see_shush_yes
    viseme: 14
    text: "see shush yes"
    phones: [S, IY, "|", SH, AH, SH, "|", Y, EH, S]
    phones_source: hand
  - take: v14_ew_shush_we
    viseme: 14
    text: "ew shush we"
    phones: [Y, UW, "|", SH, AH, SH, "|", W, IY]
    phones_source: hand
  # Viseme 15: th as in "thick"
  - take: v15_of_thath_vo
    viseme: 15
    text: "of thath vo"
    phones: [AH, V, "|", TH, AE, TH, "|", V, OW]
    phones_source: hand
  - take: v15_dot_thath_dot
    viseme: 15
    text: "dot thath dot"
    phones: [D, AA, T, "|", TH, AE, TH, "|", D, AA, T]
    phones_source: hand
  - take: v15_oak_thath_got
    viseme: 15
    text: "oak thath got"
    phones: [OW, K, "|", TH, AE, TH, "|", G, AA, T]
    phones_source: hand
  - take: v15_um_thath_boo
    viseme: 15
    text: "um thath boo"
    phones: [AH, M, "|", TH, AE, TH, "|", B, UW]
    phones_source: hand
  - take: v15_see_thath_yes
    viseme: 15
    text: "see thath yes"
    phones: [S, IY, "|", TH, AE, TH, "|", Y, EH, S]
    phones_source: hand
  - take: v15_ew_thath_we
    viseme: 15
    text: "ew thath we"
    phones: [Y, UW, "|", TH, AE, TH, "|", W, IY]
    phones_source: hand
  # Viseme 16: f / v as in "frog / vat"
  - take: v16_dot_fave_dot
    viseme: 16
    text: "dot fave dot"
    phones: [D, AA, T, "|", F, EY, V, "|", D, AA, T]
    phones_source: cmudict
  - take: v16_oak_fave_got
    viseme: 16
    text: "oak fave got"
    phones: [OW, K, "|", F, EY, V, "|", G, AA, T]
    phones_source: cmudict
  - take: v16_um_fave_boo
    viseme: 16
    text: "um fave boo"
    phones: [AH, M, "|", F, EY, V, "|", B, UW]
    phones_source: cmudict
  - take: v16_see_fave_yes
    viseme: 16
    text: "see fave yes"
    phones: [S, IY, "|", F, EY, V, "|", Y, EH, S]
    phones_source: cmudict
  - take: v16_ew_fave_we
    viseme: 16
    text: "ew fave we"
    phones: [Y, UW, "|", F, EY, V, "|", W, IY]
    phones_source: hand
  # Viseme 17: d / t / n as in "top / nod"
  - take: v17_oak_dot_got
    viseme: 17
    text: "oak dot got"
    phones: [OW, K, "|", D, AA, T, "|", G, AA, T]
    phones_source: cmudict
  - take: v17_um_dot_boo
    viseme: 17
    text: "um dot boo"
    phones: [AH, M, "|", D, AA, T, "|", B, UW]
    phones_source: cmudict
  - take: v17_see_dot_yes
    viseme: 17
    text: "see dot yes"
    phones: [S, IY, "|", D, AA, T, "|", Y, EH, S]
    phones_source: cmudict
  - take: v17_ew_dot_we
    viseme: 17
    text: "ew dot we"
    phones: [Y, UW, "|", D, AA, T, "|", W, IY]
    phones_source: hand
  # Viseme 18: k / g / ng as in "cat / got / sing"
  - take: v18_um_kong_we
    viseme: 18
    text: "um kong we"
    phones: [AH, M, "|", K, AO, NG, "|", W, IY]
    phones_source: cmudict
    note: "as printed; the pattern of the other groups would give 'um kong boo' (so 18->19 is not recorded by any entry)."
  - take: v18_see_kong_yes
    viseme: 18
    text: "see kong yes"
    phones: [S, IY, "|", K, AO, NG, "|", Y, EH, S]
    phones_source: cmudict
  - take: v18_ew_kong_we
    viseme: 18
    text: "ew kong we"
    phones: [Y, UW, "|", K, AO, NG, "|", W, IY]
    phones_source: hand
  # Viseme 19: p / b / m as in "pot / bet / mom"
  - take: v19_see_bomb_yes
    viseme: 19
    text: "see bomb yes"
    phones: [S, IY, "|", B, AA, M, "|", Y, EH, S]
    phones_source: cmudict
  - take: v19_ew_bomb_we
    viseme: 19
    text: "ew bomb we"
    phones: [Y, UW, "|", B, AA, M, "|", W, IY]
    phones_source: hand
