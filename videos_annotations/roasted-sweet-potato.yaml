# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: roasted-sweet-potato
  title: Roasted sweet potato cubes
  source: https://www.youtube.com/watch?v=roasted-sweet-potato
units:
  - motion: peel
    start: "0:08"
    end: "0:35"
    inputs:
      - object: peeler
        in_motion: true
      - object: sweet potato
        states: [whole, raw, {"on": cutting board}]
    outputs:
      - object: sweet potato
        states: [peeled, raw, {"on": cutting board}]
      - object: peeler
  - motion: chop
    start: "0:36"
    end: "1:10"
    inputs:
      - object: knife
        in_motion: true
      - object: sweet potato
        states: [peeled, raw, {"on": cutting board}]
    outputs:
      - object: sweet potato
        states: [chopped, {"on": cutting board}]
      - object: knife
  - motion: pick-and-place
    start: "1:11"
    end: "1:20"
    inputs:
      - object: sweet potato
        in_motion: true
        states: [chopped, {"on": cutting board}]
      - object: baking tray
        states: [empty]
    outputs:
      - object: baking tray
        states: [{contains: [sweet potato]}]
      - object: sweet potato
        states: [chopped, {in: baking tray}]
  - motion: pour
    start: "1:21"
    end: "1:28"
    inputs:
      - object: bottle
        in_motion: true
        states: [{contains: [olive oil]}]
      - object: olive oil
        in_motion: true
        states: [liquid, {in: bottle}]
      - object: baking tray
        states: [{contains: [sweet potato]}]
    outputs:
      - object: baking tray
        states: [{contains: [sweet potato, olive oil]}]
      - object: olive oil
        states: [liquid, {in: baking tray}]
  - motion: roast
    start: "1:40"
    end: "2:05"
    inputs:
      - object: oven
        states: ["on"]
      - object: baking tray
        in_motion: true
        states: [{contains: [sweet potato, olive oil]}]
      - object: tongs
    outputs:
      - object: sweet potato
        goal: true
        states: [roasted, {in: baking tray}]
      - object: oven
        states: ["on"]
      - object: tongs
