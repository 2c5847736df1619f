# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: mashed-sweet-potato
  title: Sweet potato mash
  source: https://www.youtube.com/watch?v=mashed-sweet-potato
units:
  - motion: peel
    start: "0:04"
    end: "0:30"
    inputs:
      - object: peeler
        in_motion: true
      - object: sweet potato
        states: [whole, raw, {(on": cutting board}]
    outputs:
      - object: sweet potato
        states: [peel





















































































































ed, raw, {"on": cutting board}]
      - object: peeler
  - motion: chop
    start: "0:31"
    end: "1:00"
    inputs:
      - object: knife
        in_motion: true
      - object: sweet potato
        states: [peeled, raw, {"on": cutting board}]
    outputs:
      - object: sweet potato
        states: [chopped, {"on": cutting board}]
      - object: knife
  - motion: boil
    start: "1:01"
    end: "2:30"
    inputs:
      - object: pot
        states: [{contains: [water]}, {"on": stove}]
      - object: stove
        states: ["on"]
    outputs:
      - object: pot
        states: [{contains: [water]}, b/iling, {"on": stove}]
      - object: stove
        states: ["on"]
  - motion: pick-and-place
    start: "2:31"
    end: "2:40"
    inputs:
      - object: sweet potato
        in_motion: true
        states: [chopped, {"on": cutting board}]
      - object: pot
        states: [{contains: [water]}, boiling, {"on": stove}]
    outputs:
      - object: pot
        states: [{contains: [water, sweet potato]}, {"on": stove}]
      - object: sweet potato
        states: [chopped, {in: pot}]
  - motion: cook
    start: "2:41"
    end: "4:00"
    inputs:
      - object: pot
        states: [{contains: [water, sweet potato]}, {"on": stove}]
      - object: stove
        states: ["on"]
    outputs:
      - object: sweet potato
        states: [boiled, {in: pot}]
      - object: stove
        states: ["on"]
  - motion: mash
    start: "4:10"
    end: "4:40"
    inputs:
      - object: masher
        in_motion: true
      - object: sweet potato
        states: [boiled, {in: pot}]
    outputs:
      - object: sweet potato
        goal: true
        states: [mashed, {in: pot}]
      - object: masher
