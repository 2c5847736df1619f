# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: whipped-cream
  title: Whipped cream by hand
  source: https://www.youtube.com/watch?v=whipped-cream
units:
  - motion: pour
    start: "0:05"
    end: "0:15"
    inputs:
      - object: carton
        in_motion: true
        states: [{contains: [heavy cream]}]
      - object: mixing bowl
        states: [empty]
    outputs:
      - object: mixing bowl
        states: [{contains: [heavy cream]}]
      - object: carton
        states: [empty]
  - motion: pour
    start: "0:16"
    end: "0:22"
    inputs:
      - object: spoon
        in_motion: true
        states: [{contains: [sugar]}]
      - object: mixing bowl
        states: [{contains: [heavy cream]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [heavy cream, sugar]}]
  - motion: whisk
    start: "0:23"
    end: "2:40"
    inputs:
      - object: whisk
        in_motion: true
      - object: mixing bowl
        states: [{contains: [heavy cream, sugar]}]
    outputs:
      - object: whipped cream
        goal: true
        states: [whipped, creamy, {in: mixing bowl}]
      - object: whisk
