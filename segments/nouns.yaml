# The nouns map of foon-annotate --segments: what the nouns of a segment (EPIC-KITCHENS'
# nouns and noun classes, the nouns of an ELAN or VIA narration) become in a draft: the
# FOON label of each object and its class, which the verbs map's rules may ask for (put a
# seasoning: sprinkle it). Edit it, or pass another with --nouns FILE;
# docs/annotating.md ("Starting from existing segments") explains every key. The class
# keys are EPIC-KITCHENS' (D. Damen et al., CC BY-NC 4.0), the labels the lab's FOON-111's.
#
# EPIC-KITCHENS writes a noun as its head and then its modifiers, "board:cutting": a noun
# is looked up as written, then (for a CSV row) as its noun class, then as its head (the
# part before ':' of EPIC's nouns, the last word of a narration's); a noun found but not
# listed itself is written as it reads ("olive oil" for oil:olive), a part of a noun
# ("piece:meat", see `parts`) as the noun's label. A noun found nowhere is kept as written
# and listed at the end.
#
# An entry: the noun (as EPIC writes it, or as narrated) and {label: FOON label, class:
# its class}; a label of its own reads the entry too ("cutting board" finds board:chopping).

# Each release's noun class keys in the order of their ids (a CSV row's noun_class and
# all_noun_classes).
classes:
  EPIC-KITCHENS-100: [tap, spoon, plate, cupboard, knife, pan, lid, bowl, drawer, sponge, glass, hand, fridge,
    cup, fork, bottle, onion, cloth, "board:chopping", bag, spatula, container, "liquid:washing", box, hob, dough,
    package, water, meat, pot, potato, oil, cheese, bread, food, tray, bin, pepper, salt, colander, jar, carrot,
    top, tomato, kettle, pasta, oven, sauce, skin, paper, "maker:coffee", garlic, towel, egg, rubbish, rice,
    mushroom, chicken, cutlery, coffee, glove, can, leaf, sink, milk, heat, jug, aubergine, salad, chilli,
    dishwasher, mixture, cucumber, clothes, peach, flour, courgette, filter, butter, scissors, chopstick, tofu,
    blender, olive, mat, spice, sausage, "peeler:potato", napkin, cover, microwave, pizza, button,
    "towel:kitchen", vegetable, stock, grater, ladle, yoghurt, cereal, "wrap:plastic", broccoli, sugar, brush,
    biscuit, lemon, juicer, wrap, scale, rest, "rack:drying", alarm, salmon, freezer, light, spreads, squash,
    leek, cap, fish, lettuce, curry, seed, foil, "machine:washing", corn, soup, oatmeal, "onion:spring", clip,
    lighter, ginger, tea, nut, vinegar, holder, "pin:rolling", pie, powder, burger, book, "shell:egg", tongs,
    cream, pork, oregano, banana, "processor:food", paste, recipe, liquid, "choi:pak", "cooker:slow", plug,
    utensil, noodle, salami, kitchen, teapot, floor, tuna, lime, omelette, bacon, sandwich, phone, thermometer,
    orange, basket, parsley, "spinner:salad", tablet, presser, coriander, "opener:bottle", cake, avocado, lentil,
    blueberry, "fan:extractor", "cellar:salt", hummus, chair, juice, pancake, "bean:green", toaster, apple,
    chocolate, ice, knob, handle, wine, pea, pith, yeast, coconut, fishcakes, spinach, apron, raisin, basil,
    grape, kale, wire, asparagus, paprika, mango, caper, drink, stalk, turmeric, whetstone, kiwi, bean, thyme,
    "finger:lady", beef, whisk, blackberry, slicer, "control:remote", label, celery, cabbage, hoover, breadstick,
    roll, cocktail, crisp, ladder, beer, "pan:dust", battery, "powder:washing", backpack, cumin, "cutter:pizza",
    air, pear, quorn, funnel, wall, strawberry, almond, tv, "scotch:egg", shelf, straw, stand,
    "machine:sous:vide", masher, "guard:hand", shrimp, fruit, artichoke, cork, cherry, sprout, "mat:sushi",
    "stick:crab", "ring:onion", pestle, window, gin, bar, mint, heater, "grass:lemon", rubber, gherkin,
    breadcrumb, watch, melon, cinnamon, popcorn, dumpling, rosemary, power, syrup, candle, pineapple, sheets,
    soda, raspberry, airer, balloon, turkey, computer, key, pillow, pen, face, plum, whiskey, "door:kitchen",
    tape, camera, cd, "extract:vanilla", "hand:left", "hand:right", foot, "glove:left", "glove:right"]
  EPIC-KITCHENS-55: ["Nothing", pan, "pan:dust", tap, plate, knife, bowl, spoon, cupboard, drawer, fridge, lid,
    hand, onion, "onion:spring", pot, glass, water, fork, "board:chopping", bag, sponge, spatula, cup, oil, bin,
    meat, potato, bottle, container, tomato, salt, cloth, sink, "door:kitchen", pasta, "dish:soap", food, kettle,
    box, carrot, sauce, colander, milk, rice, garlic, pepper, hob, dough, dishwasher, egg, cheese, bread, table,
    salad, microwave, oven, "cooker:slow", coffee, filter, jar, "rack:drying", chicken, tray, mixture, towel,
    "towel:kitchen", peach, skin, courgette, "liquid:washing", liquid, leaf, lettuce, "leaf:mint", cutlery,
    scissors, package, top, spice, tortilla, paper, "machine:washing", olive, sausage, "glove:oven",
    "peeler:potato", can, mat, "mat:sushi", vegetable, "wrap:plastic", wrap, flour, cucumber, curry, cereal,
    napkin, soap, squash, fish, chilli, cover, sugar, aubergine, jug, heat, leek, rubbish, ladle, mushroom, stock,
    freezer, light, pizza, ball, yoghurt, chopstick, grape, ginger, banana, oregano, tuna, kitchen, salmon,
    basket, "maker:coffee", roll, brush, lemon, clothes, grater, strainer, bacon, avocado, blueberry, pesto,
    utensil, "bean:green", floor, lime, foil, grill, ingredient, scale, "paste:garlic", "processor:food",
    "nut:pine", butter, "butter:peanut", shelf, timer, rinse, tablecloth, switch, "powder:coconut",
    "powder:washing", capsule, oat, tofu, lighter, corn, vinegar, grinder, cap, support, cream, content, tongs,
    pie, "fan:extractor", raisin, toaster, broccoli, "pin:rolling", plug, button, tea, parsley, flame, herb, base,
    "holder:filter", thyme, honey, celery, kiwi, tissue, time, clip, noodle, yeast, hummus, coconut, cabbage,
    spinach, nutella, fruit, "dressing:salad", omelette, kale, paella, chip, "opener:bottle", shirt, chair,
    sandwich, "burger:tuna", pancake, leftover, risotto, pestle, sock, pea, apron, juice, wine, dust, desk, mesh,
    oatmeal, artichoke, "remover:spot", coriander, mocha, quorn, soup, turmeric, knob, seed, boxer, paprika,
    "juicer:lime", "guard:hand", apple, tahini, finger, salami, mayonnaise, biscuit, pear, mortar, berry, beef,
    "squeezer:lime", tail, "stick:crab", supplement, phone, "shell:egg", pith, "ring:onion", cherry, cake, sprout,
    almond, mint, "flake:chilli", "cutter:pizza", nesquik, blender, scrap, backpack, melon, breadcrumb, sticker,
    shrimp, smoothie, "grass:lemon", ketchup, slicer, stand, dumpling, watch, beer, power, heater, basil,
    cinnamon, crisp, asparagus, drink, fishcakes, mustard, caper, whetstone, candle, "control:remote",
    instruction, cork, tab, masher, part, muffin, "shaker:pepper", "garni:bouquet", popcorn, envelope, chocolate,
    spot, window, syrup, "bar:cereal", croissant, coke, stereo, alarm, recipe, handle, sleeve, cumin, wire, label,
    fire, presser, air, mouse, boiler, rest, tablet, poster, trousers, form, rubber, rug, sheets,
    "pepper:cayenne", waffle, pineapple, turkey, alcohol, rosemary, lead, book, rim, gravy, straw, hat, cd,
    slipper, casserole, ladder, jambalaya, wall, tube, lamp, tarragon, heart, funnel, whisk, "driver:screw",
    trouser]

# Words that name a part of a noun: "piece:meat" is meat.
parts: [bit, bits, bottom, chunk, content, edge, end, half, layer, part, piece, pieces, remains, rest, side, slice,
  slices, stack, top, waste]

nouns:
  tap: {label: faucet, class: appliance}
  spoon: {label: spoon, class: cutlery}
  plate: {label: plate, class: crockery}
  cupboard: {label: cupboard, class: furniture}
  knife: {label: knife, class: cutlery}
  pan: {label: cooking pan, class: cookware}
  lid: {label: lid, class: container}
  bowl: {label: bowl, class: crockery}
  drawer: {label: drawer, class: furniture}
  sponge: {label: sponge, class: cleaning}
  glass: {label: drinking glass, class: crockery}
  hand: {label: hand, class: hand}
  fridge: {label: fridge, class: appliance}
  cup: {label: cup, class: crockery}
  fork: {label: fork, class: cutlery}
  bottle: {label: bottle, class: container}
  onion: {label: onion, class: vegetable}
  cloth: {label: cloth, class: cleaning}
  "board:chopping": {label: cutting board, class: utensil}
  bag: {label: bag, class: package}
  spatula: {label: spatula, class: utensil}
  container: {label: container, class: container}
  "liquid:washing": {label: dish soap, class: cleaning}
  box: {label: box, class: container}
  hob: {label: stove, class: stove}
  dough: {label: dough, class: grain}
  package: {label: packet, class: package}
  water: {label: water, class: liquid}
  meat: {label: meat, class: meat}
  pot: {label: pot, class: cookware}
  potato: {label: potato, class: vegetable}
  oil: {label: oil, class: liquid}
  cheese: {label: cheese, class: dairy}
  bread: {label: bread, class: grain}
  food: {label: food, class: food}
  tray: {label: baking tray, class: cookware}
  bin: {label: trash bin, class: rubbish}
  pepper: {label: sweet pepper, class: vegetable}
  salt: {label: salt, class: seasoning}
  colander: {label: colander, class: utensil}
  jar: {label: jar, class: container}
  carrot: {label: carrot, class: vegetable}
  top: {label: counter, class: furniture}
  tomato: {label: tomato, class: vegetable}
  kettle: {label: kettle, class: appliance}
  pasta: {label: pasta, class: grain}
  oven: {label: oven, class: appliance}
  sauce: {label: sauce, class: liquid}
  skin: {label: skin, class: peelings}
  paper: {label: paper, class: material}
  "maker:coffee": {label: coffee maker, class: appliance}
  garlic: {label: garlic, class: vegetable}
  towel: {label: towel, class: material}
  egg: {label: egg, class: dairy}
  rubbish: {label: trash, class: rubbish}
  rice: {label: rice, class: grain}
  mushroom: {label: mushroom, class: vegetable}
  chicken: {label: chicken, class: meat}
  cutlery: {label: cutlery, class: cutlery}
  coffee: {label: coffee, class: liquid}
  glove: {label: glove, class: material}
  can: {label: can, class: container}
  leaf: {label: leaf, class: vegetable}
  sink: {label: sink, class: furniture}
  milk: {label: milk, class: liquid}
  heat: {label: heat, class: appliance}
  jug: {label: jug, class: crockery}
  aubergine: {label: eggplant, class: vegetable}
  salad: {label: salad, class: food}
  chilli: {label: chili pepper, class: seasoning}
  dishwasher: {label: dishwasher, class: appliance}
  mixture: {label: mixture, class: food}
  cucumber: {label: cucumber, class: vegetable}
  clothes: {label: clothes, class: material}
  peach: {label: peach, class: fruit}
  flour: {label: flour, class: grain}
  courgette: {label: zucchini, class: vegetable}
  filter: {label: filter, class: utensil}
  butter: {label: butter, class: dairy}
  scissors: {label: scissors, class: utensil}
  chopstick: {label: chopstick, class: utensil}
  tofu: {label: tofu, class: meat}
  blender: {label: blender, class: appliance}
  olive: {label: olive, class: fruit}
  mat: {label: mat, class: material}
  spice: {label: spice, class: seasoning}
  sausage: {label: sausage, class: meat}
  "peeler:potato": {label: peeler, class: utensil}
  napkin: {label: napkin, class: material}
  cover: {label: cover, class: container}
  microwave: {label: microwave, class: appliance}
  pizza: {label: pizza, class: food}
  button: {label: button, class: appliance}
  "towel:kitchen": {label: paper towel, class: material}
  vegetable: {label: vegetable, class: vegetable}
  stock: {label: stock, class: liquid}
  grater: {label: grater, class: utensil}
  ladle: {label: ladle, class: utensil}
  yoghurt: {label: yoghurt, class: dairy}
  cereal: {label: cereal, class: grain}
  "wrap:plastic": {label: plastic wrap, class: material}
  broccoli: {label: broccoli, class: vegetable}
  sugar: {label: sugar, class: seasoning}
  brush: {label: brush, class: cleaning}
  biscuit: {label: biscuit, class: grain}
  lemon: {label: lemon, class: fruit}
  juicer: {label: juicer, class: utensil}
  wrap: {label: wrap, class: material}
  scale: {label: scale, class: appliance}
  rest: {label: rest, class: other}
  "rack:drying": {label: drying rack, class: furniture}
  alarm: {label: alarm, class: appliance}
  salmon: {label: salmon, class: meat}
  freezer: {label: freezer, class: appliance}
  light: {label: light, class: appliance}
  spreads: {label: spreads, class: food}
  squash: {label: squash, class: vegetable}
  leek: {label: leek, class: vegetable}
  cap: {label: cap, class: container}
  fish: {label: fish, class: meat}
  lettuce: {label: lettuce, class: vegetable}
  curry: {label: curry, class: food}
  seed: {label: seed, class: fruit}
  foil: {label: aluminium foil, class: material}
  "machine:washing": {label: washing machine, class: appliance}
  corn: {label: corn, class: vegetable}
  soup: {label: soup, class: food}
  oatmeal: {label: oatmeal, class: grain}
  "onion:spring": {label: scallion, class: vegetable}
  clip: {label: clip, class: utensil}
  lighter: {label: lighter, class: utensil}
  ginger: {label: ginger, class: vegetable}
  tea: {label: tea, class: liquid}
  nut: {label: nut, class: fruit}
  vinegar: {label: vinegar, class: liquid}
  holder: {label: holder, class: utensil}
  "pin:rolling": {label: rolling pin, class: utensil}
  pie: {label: pie, class: grain}
  powder: {label: powder, class: seasoning}
  burger: {label: burger, class: meat}
  book: {label: book, class: other}
  "shell:egg": {label: eggshell, class: peelings}
  tongs: {label: tongs, class: utensil}
  cream: {label: cream, class: liquid}
  pork: {label: pork, class: meat}
  oregano: {label: oregano, class: seasoning}
  banana: {label: banana, class: fruit}
  "processor:food": {label: food processor, class: appliance}
  paste: {label: paste, class: liquid}
  recipe: {label: recipe, class: other}
  liquid: {label: liquid, class: other}
  "choi:pak": {label: pak choi, class: vegetable}
  "cooker:slow": {label: slow cooker, class: appliance}
  plug: {label: plug, class: appliance}
  utensil: {label: utensil, class: utensil}
  noodle: {label: noodle, class: grain}
  salami: {label: salami, class: meat}
  kitchen: {label: kitchen, class: furniture}
  teapot: {label: teapot, class: container}
  floor: {label: floor, class: furniture}
  tuna: {label: tuna, class: meat}
  lime: {label: lime, class: fruit}
  omelette: {label: omelette, class: dairy}
  bacon: {label: bacon, class: meat}
  sandwich: {label: sandwich, class: food}
  phone: {label: phone, class: appliance}
  thermometer: {label: thermometer, class: utensil}
  orange: {label: orange, class: fruit}
  basket: {label: basket, class: container}
  parsley: {label: parsley, class: seasoning}
  "spinner:salad": {label: salad spinner, class: utensil}
  tablet: {label: tablet, class: cleaning}
  presser: {label: presser, class: utensil}
  coriander: {label: coriander, class: seasoning}
  "opener:bottle": {label: bottle opener, class: utensil}
  cake: {label: cake, class: grain}
  avocado: {label: avocado, class: fruit}
  lentil: {label: lentil, class: grain}
  blueberry: {label: blueberry, class: fruit}
  "fan:extractor": {label: extractor fan, class: appliance}
  "cellar:salt": {label: salt shaker, class: container}
  hummus: {label: hummus, class: liquid}
  chair: {label: chair, class: furniture}
  juice: {label: juice, class: liquid}
  pancake: {label: pancake, class: grain}
  "bean:green": {label: green bean, class: vegetable}
  toaster: {label: toaster, class: appliance}
  apple: {label: apple, class: fruit}
  chocolate: {label: chocolate, class: food}
  ice: {label: ice, class: other}
  knob: {label: knob, class: appliance}
  handle: {label: handle, class: cookware}
  wine: {label: wine, class: liquid}
  pea: {label: pea, class: vegetable}
  pith: {label: pith, class: peelings}
  yeast: {label: yeast, class: grain}
  coconut: {label: coconut, class: fruit}
  fishcakes: {label: fishcakes, class: food}
  spinach: {label: spinach, class: vegetable}
  apron: {label: apron, class: material}
  raisin: {label: raisin, class: fruit}
  basil: {label: basil, class: seasoning}
  grape: {label: grape, class: fruit}
  kale: {label: kale, class: vegetable}
  wire: {label: wire, class: appliance}
  asparagus: {label: asparagus, class: vegetable}
  paprika: {label: paprika, class: seasoning}
  mango: {label: mango, class: fruit}
  caper: {label: caper, class: seasoning}
  drink: {label: drink, class: liquid}
  stalk: {label: stalk, class: vegetable}
  turmeric: {label: turmeric, class: seasoning}
  whetstone: {label: whetstone, class: utensil}
  kiwi: {label: kiwi, class: fruit}
  bean: {label: bean, class: vegetable}
  thyme: {label: thyme, class: seasoning}
  "finger:lady": {label: okra, class: vegetable}
  beef: {label: beef, class: meat}
  whisk: {label: whisk, class: utensil}
  blackberry: {label: blackberry, class: fruit}
  slicer: {label: slicer, class: utensil}
  "control:remote": {label: remote control, class: appliance}
  label: {label: label, class: material}
  celery: {label: celery, class: vegetable}
  cabbage: {label: cabbage, class: vegetable}
  hoover: {label: hoover, class: appliance}
  breadstick: {label: breadstick, class: grain}
  roll: {label: roll, class: grain}
  cocktail: {label: cocktail, class: liquid}
  crisp: {label: crisp, class: food}
  ladder: {label: ladder, class: furniture}
  beer: {label: beer, class: liquid}
  "pan:dust": {label: dustpan, class: cleaning}
  battery: {label: battery, class: appliance}
  "powder:washing": {label: washing powder, class: cleaning}
  backpack: {label: backpack, class: container}
  cumin: {label: cumin, class: seasoning}
  "cutter:pizza": {label: pizza cutter, class: utensil}
  air: {label: air, class: other}
  pear: {label: pear, class: fruit}
  quorn: {label: quorn, class: meat}
  funnel: {label: funnel, class: utensil}
  wall: {label: wall, class: furniture}
  strawberry: {label: strawberry, class: fruit}
  almond: {label: almond, class: fruit}
  tv: {label: tv, class: appliance}
  "scotch:egg": {label: scotch egg, class: food}
  shelf: {label: shelf, class: furniture}
  straw: {label: straw, class: utensil}
  stand: {label: stand, class: furniture}
  "machine:sous:vide": {label: sous vide machine, class: appliance}
  masher: {label: masher, class: utensil}
  "guard:hand": {label: hand guard, class: material}
  shrimp: {label: shrimp, class: meat}
  fruit: {label: fruit, class: fruit}
  artichoke: {label: artichoke, class: vegetable}
  cork: {label: cork, class: container}
  cherry: {label: cherry, class: fruit}
  sprout: {label: sprout, class: vegetable}
  "mat:sushi": {label: sushi mat, class: utensil}
  "stick:crab": {label: crab stick, class: meat}
  "ring:onion": {label: onion ring, class: food}
  pestle: {label: pestle, class: utensil}
  window: {label: window, class: furniture}
  gin: {label: gin, class: liquid}
  bar: {label: bar, class: other}
  mint: {label: mint, class: seasoning}
  heater: {label: heater, class: appliance}
  "grass:lemon": {label: lemon grass, class: vegetable}
  rubber: {label: rubber, class: material}
  gherkin: {label: gherkin, class: vegetable}
  breadcrumb: {label: breadcrumb, class: grain}
  watch: {label: watch, class: appliance}
  melon: {label: melon, class: fruit}
  cinnamon: {label: cinnamon, class: seasoning}
  popcorn: {label: popcorn, class: food}
  dumpling: {label: dumpling, class: food}
  rosemary: {label: rosemary, class: seasoning}
  power: {label: power, class: appliance}
  syrup: {label: syrup, class: liquid}
  candle: {label: candle, class: furniture}
  pineapple: {label: pineapple, class: fruit}
  sheets: {label: sheets, class: material}
  soda: {label: soda, class: liquid}
  raspberry: {label: raspberry, class: fruit}
  airer: {label: airer, class: furniture}
  balloon: {label: balloon, class: other}
  turkey: {label: turkey, class: meat}
  computer: {label: computer, class: appliance}
  key: {label: key, class: utensil}
  pillow: {label: pillow, class: material}
  pen: {label: pen, class: utensil}
  face: {label: face, class: other}
  plum: {label: plum, class: fruit}
  whiskey: {label: whiskey, class: liquid}
  "door:kitchen": {label: kitchen door, class: furniture}
  tape: {label: tape, class: utensil}
  camera: {label: camera, class: appliance}
  cd: {label: cd, class: appliance}
  "extract:vanilla": {label: vanilla extract, class: food}
  "hand:left": {label: hand, class: hand}
  "hand:right": {label: hand, class: hand}
  foot: {label: foot, class: hand}
  "glove:left": {label: glove, class: material}
  "glove:right": {label: glove, class: material}
  "Nothing": {label: nothing, class: other}
  "dish:soap": {label: dish soap, class: cleaning}
  table: {label: table, class: furniture}
  "leaf:mint": {label: mint, class: seasoning}
  tortilla: {label: tortilla, class: grain}
  "glove:oven": {label: oven mitt, class: material}
  soap: {label: soap, class: cleaning}
  ball: {label: ball, class: other}
  strainer: {label: strainer, class: utensil}
  pesto: {label: pesto, class: liquid}
  grill: {label: grill, class: stove}
  ingredient: {label: ingredient, class: food}
  "paste:garlic": {label: garlic paste, class: liquid}
  "nut:pine": {label: pine nut, class: fruit}
  "butter:peanut": {label: peanut butter, class: food}
  timer: {label: timer, class: appliance}
  rinse: {label: rinse, class: other}
  tablecloth: {label: tablecloth, class: material}
  switch: {label: switch, class: appliance}
  "powder:coconut": {label: coconut milk powder, class: seasoning}
  capsule: {label: capsule, class: container}
  oat: {label: oat, class: grain}
  grinder: {label: grinder, class: utensil}
  support: {label: support, class: other}
  content: {label: content, class: food}
  flame: {label: flame, class: other}
  herb: {label: herb, class: seasoning}
  base: {label: base, class: other}
  "holder:filter": {label: filter holder, class: utensil}
  honey: {label: honey, class: liquid}
  tissue: {label: tissue, class: material}
  time: {label: time, class: other}
  nutella: {label: nutella, class: food}
  "dressing:salad": {label: salad dressing, class: liquid}
  paella: {label: paella, class: food}
  chip: {label: chip, class: food}
  shirt: {label: shirt, class: material}
  "burger:tuna": {label: tuna patty, class: meat}
  leftover: {label: leftover, class: food}
  risotto: {label: risotto, class: food}
  sock: {label: sock, class: material}
  dust: {label: dust, class: rubbish}
  desk: {label: desk, class: furniture}
  mesh: {label: mesh, class: utensil}
  "remover:spot": {label: stain remover, class: cleaning}
  mocha: {label: mocha, class: liquid}
  boxer: {label: boxer, class: material}
  "juicer:lime": {label: lime squeezer, class: utensil}
  tahini: {label: tahini, class: liquid}
  finger: {label: finger, class: hand}
  mayonnaise: {label: mayonnaise, class: liquid}
  mortar: {label: mortar, class: utensil}
  berry: {label: berry, class: fruit}
  "squeezer:lime": {label: lime squeezer, class: utensil}
  tail: {label: tail, class: meat}
  supplement: {label: supplement, class: food}
  "flake:chilli": {label: chili flakes, class: seasoning}
  nesquik: {label: nesquik, class: seasoning}
  scrap: {label: scrap, class: rubbish}
  sticker: {label: sticker, class: material}
  smoothie: {label: smoothie, class: liquid}
  ketchup: {label: ketchup, class: liquid}
  mustard: {label: mustard, class: liquid}
  instruction: {label: instruction, class: other}
  tab: {label: tab, class: other}
  part: {label: part, class: other}
  muffin: {label: muffin, class: grain}
  "shaker:pepper": {label: pepper shaker, class: container}
  "garni:bouquet": {label: bouquet garni, class: seasoning}
  envelope: {label: envelope, class: material}
  spot: {label: spot, class: other}
  "bar:cereal": {label: cereal bar, class: grain}
  croissant: {label: croissant, class: grain}
  coke: {label: coke, class: liquid}
  stereo: {label: stereo, class: appliance}
  sleeve: {label: sleeve, class: material}
  fire: {label: fire, class: other}
  mouse: {label: mouse, class: other}
  boiler: {label: boiler, class: appliance}
  poster: {label: poster, class: material}
  trousers: {label: trousers, class: material}
  form: {label: form, class: other}
  rug: {label: rug, class: material}
  "pepper:cayenne": {label: cayenne pepper, class: seasoning}
  waffle: {label: waffle, class: grain}
  alcohol: {label: alcohol, class: liquid}
  lead: {label: lead, class: other}
  rim: {label: rim, class: other}
  gravy: {label: gravy, class: liquid}
  hat: {label: hat, class: material}
  slipper: {label: slipper, class: material}
  casserole: {label: casserole, class: cookware}
  jambalaya: {label: jambalaya, class: food}
  tube: {label: tube, class: container}
  lamp: {label: lamp, class: appliance}
  tarragon: {label: tarragon, class: seasoning}
  heart: {label: heart, class: other}
  "driver:screw": {label: screwdriver, class: utensil}
  trouser: {label: trousers, class: material}
  # Nouns of a class that are another thing than the class says.
  pepper:black: {label: black pepper, class: seasoning}
  pan:frying: {label: cooking pan, class: cookware}
  board:cutting: {label: cutting board, class: utensil}
  leaf:lettuce: {label: lettuce, class: vegetable}
  oil:olive: {label: olive oil, class: liquid}
  powder:curry: {label: curry powder, class: seasoning}
  packaging: {label: packet, class: package}
  packet: {label: packet, class: package}
