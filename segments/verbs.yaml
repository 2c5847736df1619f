# The verbs map of foon-annotate --segments: what the verb of a segment (EPIC-KITCHENS'
# verb and verb class, the verb of an ELAN or VIA narration) becomes in a draft annotation.
# Edit it, or pass another with --verbs FILE; docs/annotating.md ("Starting from existing
# segments") explains every key. The motions are the lab's FOON-111 motion labels.
#
# A segment's verb is looked up as the word used ("slice", "put-down"), then in `words`
# (a word of another verb: grab is take), then as its EPIC-KITCHENS class, then as the
# word's head (the part before its first '-': slice-into is slice), then the head in
# `words`. A verb found nowhere is kept as written, as the motion, and listed at the end.
#
# An entry says:
#   motion:  the motion label
#   before:  the states its first object is in before the motion (the verb implies them)
#   after:   the states its first object is in after it
#   into:    true: the verb puts its first object in (or on) another, its container: the
#            last object the narration names after in/into/inside/on/onto (else a
#            container is to be completed)
#   tool:    an object the motion always moves, added when the segment names none
#   words:   entries by the word used (its head: slice-into is slice), for a class that
#            holds several motions
#   nouns:   entries by the class of its first object (the nouns map's `class`)
#   containers: entries by the class of its container
# An entry under words, nouns or containers keeps what it does not say from the one it is
# under; nouns and containers apply after words.

# Each release's verb class keys in the order of their ids (a CSV row's verb_class).
classes:
  EPIC-KITCHENS-100: [take, put, wash, open, close, insert, turn-on, cut, turn-off, pour, mix, move, remove, throw,
    dry, shake, scoop, adjust, squeeze, peel, empty, press, flip, turn, check, scrape, fill, apply, fold, scrub, break,
    pull, pat, lift, hold, eat, wrap, filter, look, unroll, sort, hang, sprinkle, rip, spray, cook, add, roll, search,
    crush, stretch, knead, divide, set, feel, rub, soak, brush, sharpen, drop, drink, slide, water, gather, attach,
    turn-down, coat, transition, wear, measure, increase, unscrew, wait, lower, form, smell, use, grate, screw, let-go,
    finish, stab, serve, uncover, unwrap, choose, lock, flatten, switch, carry, season, unlock, prepare, bake, mark,
    bend, unfreeze]
  EPIC-KITCHENS-55: [take, put, open, close, wash, cut, mix, pour, throw, move, remove, dry, turn-on, turn, shake,
    turn-off, peel, adjust, empty, scoop, check, squeeze, insert, press, fill, add, scrape, sharpen, wrap, roll,
    sprinkle, break, flip, hang, hold, sort, apply, crush, search, sample, knead, set, walk, divide, spray, use, fold,
    cook, filter, scrub, look, finish, soak, brush, pull, pat, form, measure, drink, choose, serve, drop, wear, rip, tip,
    turn-down, gather, eat, stack, store, switch, increase, carry, lift, twist, sweep, rub, unwrap, stab, attach,
    stretch, lower, prepare, unscrew, season, video, tap-off, set-off, squirt, load, unroll, water, do, flatten,
    uncover, slide, unplug, level, tear-out, feel, fix, spill, pack, bake, blow, sit-on, count, dip, cool, flush, knife,
    fork, swirl, stick, pet-down, realize, weigh, defoliate, deseed, tessellate, unfreeze, decide-if, let-out, save,
    reverse]

# Verbs whose segments a FOON does not want (looking, waiting, walking, tasting, holding):
# no unit, counted.
skip: [adjust, blow, bend, check, choose, count, decide-if, do, drink, dry, eat, feel, finish, fix, flush, fork, hang,
  hold, increase, knife, let-go, let-out, level, lock, look, lower, mark, pat, pet-down, prepare, pull, realize,
  reverse, sample, save, search, set, set-off, sharpen, sit-on, smell, spill, stick, stretch, switch, tessellate,
  transition, turn, turn-down, unlock, unplug, use, video, wait, walk, water, wear, weigh]

words:
  get: take
  grab: take
  pick: take
  pick-up: take
  fetch: take
  collect: gather
  place: put
  put-down: put
  set-down: put
  lay: put
  return: put
  replace: put
  put-in: insert
  put-into: insert
  put-inside: insert
  place-in: insert
  place-into: insert
  take-out: remove
  take-off: remove
  get-out: remove
  pull-out: remove
  rinse: wash
  clean: wash
  wipe: wash
  lather: wash
  soap: wash
  scour: scrub
  switch-on: turn-on
  light: turn-on
  start: turn-on
  switch-off: turn-off
  chop: cut
  slice: cut
  dice: cut
  halve: cut
  trim: cut
  mince: cut
  stir: mix
  whisk: mix
  beat: mix
  blend: mix
  transfer: move
  discard: throw
  toss: throw
  bin: throw
  spoon: scoop
  ladle: scoop
  spread: apply
  smear: apply
  crack: break
  snap: break
  grind: crush
  mash: crush
  drain: filter
  strain: filter
  tear: rip
  fry: cook
  boil: cook
  heat: cook
  toast: cook
  steam: cook
  stir-fry: cook
  combine: add
  cover: wrap
  seal: wrap
  salt: season
  drizzle: pour
  scatter: sprinkle
  unpack: unwrap
  shape: form
  separate: divide
  split: divide
  detach: divide
  dip: coat
  marinate: coat
  taste: sample
  enter: transition
  inspect: check
  see: look
  watch: look
  find: search
  tighten: screw
  defrost: unfreeze
  plate: serve
  walk-to: walk
  turn-over: flip

verbs:
  take:
    motion: pick-and-place
    nouns:
      peelings: {motion: peel}
  gather: {motion: pick-and-place}
  carry: {motion: pick-and-place}
  lift: {motion: pick-and-place}
  slide: {motion: pick-and-place}
  sort: {motion: pick-and-place}
  stack: {motion: pick-and-place}
  load: {motion: pick-and-place}
  pack: {motion: pick-and-place}
  serve: {motion: pick-and-place, into: true}
  put:
    motion: pick-and-place
    into: true
    nouns:
      seasoning: {motion: sprinkle}
    containers:
      appliance: {motion: put inside}
  store: {motion: pick-and-place, into: true}
  insert:
    motion: pick-and-place
    into: true
    nouns:
      seasoning: {motion: sprinkle}
    containers:
      appliance: {motion: put inside}
  move: {motion: pick-and-place, into: true}
  drop: {motion: pick-and-place, into: true}
  remove:
    motion: remove
    nouns:
      peelings: {motion: peel}
  throw: {motion: throw away, into: true}
  open:
    motion: open
    before: [closed]
    after: [opened]
  unscrew: {motion: open, before: [closed], after: [opened]}
  close: {motion: close, before: [opened], after: [closed]}
  screw: {motion: close, before: [opened], after: [closed]}
  twist: {motion: close, before: [opened], after: [closed]}
  turn-on: {motion: turn on, before: [off], after: ['on']}
  turn-off: {motion: turn off, before: ['on'], after: [off]}
  tap-off: {motion: turn off, before: ['on'], after: [off]}
  wash:
    motion: wash
    before: [dirty]
    after: [clean]
    words:
      rinse: {motion: rinse}
      wipe: {motion: wipe}
    nouns:
      vegetable: {after: [washed]}
      fruit: {after: [washed]}
      meat: {after: [washed]}
  scrub: {motion: wash, before: [dirty], after: [clean]}
  sweep: {motion: brush}
  cut:
    motion: cut
    after: [cut]
    tool: knife
    words:
      slice: {motion: slice, after: [sliced]}
      chop: {motion: chop, after: [chopped]}
      dice: {motion: dice, after: [diced]}
      mince: {motion: chop, after: [minced]}
      halve: {after: [halved]}
      half: {after: [halved]}
      julienne: {motion: slice, after: [sliced]}
      cut:
        nouns:
          vegetable: {motion: chop, after: [chopped]}
  peel: {motion: peel, after: [peeled]}
  deseed: {motion: remove}
  defoliate: {motion: peel}
  grate: {motion: grate, after: [grated], tool: grater}
  pour: {motion: pour, into: true}
  empty: {motion: pour, into: true}
  tip: {motion: pour, into: true}
  measure: {motion: pour, into: true}
  squirt: {motion: squeeze, into: true}
  fill: {motion: fill}
  add:
    motion: pour
    into: true
    nouns:
      seasoning: {motion: sprinkle}
  sprinkle: {motion: sprinkle, into: true}
  season: {motion: sprinkle, into: true}
  shake:
    motion: shake
    nouns:
      seasoning: {motion: sprinkle, into: true}
  swirl: {motion: shake}
  scoop:
    motion: scoop
    into: true
    containers:
      cookware: {motion: scoop and pour}
      crockery: {motion: scoop and pour}
      container: {motion: scoop and pour}
  scrape: {motion: scrape, into: true}
  mix:
    motion: mix
    words:
      stir:
        motion: stir
        nouns:
          meat: {motion: cook and stir}
        containers:
          crockery: {motion: mix}
          stove: {motion: cook and stir}
      whisk: {motion: beat}
      beat: {motion: beat}
      blend: {motion: blend}
      scramble: {motion: stir}
  squeeze: {motion: squeeze, after: [squeezed]}
  press: {motion: press}
  flatten: {motion: press}
  flip: {motion: flip, after: [flipped]}
  fold: {motion: fold}
  apply: {motion: spread}
  spray: {motion: spray}
  coat:
    motion: coat
    words:
      dip: {motion: dip}
  break:
    motion: break
    words:
      crack: {motion: crack, after: [cracked]}
  crush:
    motion: grind
    after: [ground]
    words:
      mash: {motion: mash, after: [mashed]}
  rip:
    motion: tear
  tear-out: {motion: tear}
  divide: {motion: pull apart}
  wrap:
    motion: wrap
    after: [wrapped]
    words:
      cover: {motion: cover, after: [covered]}
      lid: {motion: cover, after: [covered]}
  unwrap: {motion: unwrap, before: [wrapped]}
  uncover: {motion: uncover, before: [covered]}
  unroll: {motion: unwrap}
  roll: {motion: roll, after: [rolled]}
  form: {motion: shape, after: [shaped]}
  knead: {motion: knead, after: [kneaded]}
  filter: {motion: drain}
  soak: {motion: soak, after: [soaked]}
  rub: {motion: rub}
  brush: {motion: brush}
  attach: {motion: attach}
  stab: {motion: poke}
  cook:
    motion: cook
    after: [cooked]
    words:
      fry: {motion: fry, after: [fried]}
      boil: {motion: boil}
      heat: {motion: heat, after: [heated]}
      stir-fry: {motion: cook and stir}
  bake: {motion: bake, after: [baked]}
  cool: {motion: cool down}
  unfreeze: {motion: defrost}
