# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: sweet-potato-fries
  title: Oven-baked sweet potato fries (Fig. 2 of the FOON papers)
  source: https://www.youtube.com/watch?v=sweet-potato-fries
units:
  - motion: slice
    start: "0:12"
    end: "0:41"
    inputs:
      - object: knife
        in_motion: true
      - object: sweet potato
        states: [whole, raw, {"on": cutting board}]
    outputs:
      - object: sweet potato
        states: [sliced, raw, {"on": cutting board}]
      - object: knife
  - motion: pick-and-place
    start: "0:42"
    end: "0:55"
    inputs:
      - object: sweet potato
        in_motion: true
        states: [sliced, raw, {"on": cutting board}]
      - object: baking tray
        states: [empty]
    outputs:
      - object: baking tray
        states: [{contains: [sweet potato]}]
      - object: sweet potato
        states: [sliced, raw, {in: baking tray}]
  - motion: pour
    start: "1:02"
    end: "1:10"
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
  - motion: sprinkle
    start: "1:11"
    end: "1:18"
    inputs:
      - object: salt shaker
        in_motion: true
        states: [{contains: [salt]}]
      - object: baking tray
        states: [{contains: [sweet potato, olive oil]}]
    outputs:
      - object: baking tray
        states: [{contains: [sweet potato, olive oil, salt]}]
  - motion: bake
    start: "1:30"
    end: "1:45"
    inputs:
      - object: oven
        states: ["on"]
      - object: baking tray
        in_motion: true
        states: [{contains: [sweet potato, olive oil, salt]}]
    outputs:
      - object: sweet potato fries
        goal: true
        states: [baked, {in: baking tray}]
      - object: oven
        states: ["on"]
