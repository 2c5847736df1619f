# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: strawberries-and-cream
  title: Strawberries and cream
  source: https://www.youtube.com/watch?v=strawberries-and-cream
units:
  - motion: slice
    start: "0:05"
    end: "0:50"
    inputs:
      - object: knife
        in_motion: true
      - object: strawberries
        states: [whole, {"on": cutting board}]
    outputs:
      - object: strawberries
        states: [sliced, {"on": cutting board}]
      - object: knife
  - motion: pour
    start: "0:55"
    end: "1:05"
    inputs:
      - object: carton
        in_motion: true
        states: [{contains: [heavy cream]}]
      - object: Mixing Bowl
        states: [empty]
    outputs:
      - object: Mixing Bowl
        states: [{contains: [heavy cream]}]
      - object: carton
        states: [empty]
  - motion: pour
    start: "1:06"
    end: "1:12"
    inputs:
      - object: spoon
        in_motion: true
        states: [{contains: [sugar]}]
      - object: Mixing Bowl
        states: [{contains: [heavy cream]}]
    outputs:
      - object: Mixing Bowl
        states: [{contains: [heavy cream, sugar]}]
  - motion: whisk
    start: "1:13"
    end: "3:00"
    inputs:
      - object: whisk
        in_motion: true
      - object: Mixing Bowl
        states: [{contains: [heavy cream, sugar]}]
    outputs:
      - object: whipped cream
        goal: true
        states: [whipped, creamy, {in: Mixing Bowl}]
      - object: whisk
  - motion: scoop
    start: "3:10"
    end: "3:30"
    inputs:
      - object: spoon
        in_motion: true
      - object: whipped cream
        states: [whipped, creamy, {in: Mixing Bowl}]
      - object: strawberries
        states: [sliced, {"on": cutting board}]
    outputs:
      - object: strawberries and cream
        goal: true
        states: [served, {in: bowl}]
      - object: spoon
