# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: macaroni-and-cheese
  title: Stovetop macaroni and cheese
  source: https://www.youtube.com/watch?v=macaroni-and-cheese
units:
  - motion: boil
    start: "0:10"
    end: "2:50"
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
    start: "2:55"
    end: "3:05"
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
    start: "3:06"
    end: "10:30"
    inputs:
      - object: pot
        states: [{contains: [water, macaroni]}, {"on": stove}]
      - object: macaroni
        states: [raw, {in: pot}]
      - object: stove
        states: ["on"]
    outputs:
      - object: macaroni
        states: [cooked, {in: pot}]
      - object: stove
        states: ["on"]
  - motion: drain
    start: "10:40"
    end: "11:10"
    inputs:
      - object: macaroni
        in_motion: true
        states: [cooked, {in: pot}]
      - object: colander
        states: [empty]
    outputs:
      - object: macaroni
        states: [cooked, drained, {in: colander}]
  - motion: pour
    start: "11:20"
    end: "11:30"
    inputs:
      - object: macaroni
        in_motion: true
        states: [cooked, drained, {in: colander}]
      - object: saucepan
        states: [{contains: [cheese sauce]}]
    outputs:
      - object: saucepan
        states: [{contains: [cheese sauce, macaroni]}]
  - motion: stir
    start: "11:31"
    end: "12:30"
    inputs:
      - object: spoon
        in_motion: true
      - object: saucepan
        states: [{contains: [cheese sauce, macaroni]}]
    outputs:
      - object: macaroni and cheese
        goal: true
        states: [mixed, {in: saucepan}]
      - object: spoon
