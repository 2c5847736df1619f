# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: iced-lemonade
  title: Lemonade over crushed ice
  source: https://www.youtube.com/watch?v=iced-lemonade
units:
  - motion: squeeze
    start: "0:10"
    end: "0:35"
    inputs:
      - object: lemon
        in_motion: true
        states: [halved]
      - object: pitcher
        states: [empty]
    outputs:
      - object: pitcher
        states: [{contains: [lemon juice]}]
      - object: lemon
        states: [squeezed]
  - motion: pour
    start: "0:36"
    end: "0:45"
    inputs:
      - object: measuring cup
        in_motion: true
        states: [{contains: [water]}]
      - object: pitcher
        states: [{contains: [lemon juice]}]
    outputs:
      - object: pitcher
        states: [{contains: [lemon juice, water]}]
  - motion: pour
    start: "0:46"
    end: "0:52"
    inputs:
      - object: spoon
        in_motion: true
        states: [{contains: [sugar]}]
      - object: pitcher
        states: [{contains: [lemon juice, water]}]
    outputs:
      - object: pitcher
        states: [{contains: [lemon juice, water, sugar]}]
  - motion: stir
    start: "0:53"
    end: "1:10"
    inputs:
      - object: spoon
        in_motion: true
      - object: pitcher
        states: [{contains: [lemon juice, water, sugar]}]
    outputs:
      - object: lemonade
        states: [mixed, {in: pitcher}]
      - object: spoon
  - motion: pour
    start: "1:40"
    end: "1:50"
    inputs:
      - object: lemonade
        in_motion: true
        states: [mixed, {in: pitcher}]
      - object: ice
        states: [crushed, frozen, {in: drinking glass}]
    outputs:
      - object: lemonade
        goal: true
        states: [mixed, chilled, {in: drinking glass}]
