# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: boiled-macaroni
  title: How to boil macaroni
  source: https://www.youtube.com/watch?v=boiled-macaroni
units:
  - motion: pick-and-place
    start: "0:05"
    end: "0:12"
    inputs:
      - object: pot
        in_motion: true
        states: [{contains: [water]}]
      - object: stove
        states: ["off"]
    outputs:
      - object: pot
        states: [{contains: [water]}, {"on": stove}]
      - object: stove
        states: ["off"]
  - motion: turn on
    start: "0:13"
    end: "0:15"
    inputs:
      - object: stove
        states: ["off"]
    outputs:
      - object: stove
        states: ["on"]
  - motion: boil
    start: "0:16"
    end: "3:00"
    inputs:
      - object: pot
        states: [{contains: [water]}, {"on": stove}]
      - object: stove
        states: ["on"]
    outputs:
      - object: pot
        states: [{contains: [water]}, boiling, {"on": stove}]
      - object: stove
        states: ["on"]
  - motion: pour
    start: "3:05"
    end: "3:15"
    inputs:
      - object: box
        in_motion: true
        states: [{contains: [macaroni]}]
      - object: macaroni
        in_motion: true
        states: [raw, {in: box}]
      - object: pot
        states: [{contains: [water]}, boiling, {"on": stove}]
    outputs:
      - object: pot
        states: [{contains: [water, macaroni]}, {"on": stove}]
      - object: macaroni
        states: [raw, {in: pot}]
  - motion: cook
    start: "3:16"
    end: "11:00"
    inputs:
      - object: pot
        states: [{contains: [water, macaroni]}, {"on": stove}]
      - object: macaroni
        states: [raw, {in: pot}]
      - object: stove
        states: ["on"]
    outputs:
      - object: macaroni
        goal: true
        states: [cooked, {in: pot}]
      - object: stove
        states: ["on"]
