# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: cucumber-salad
  title: Quick cucumber salad
  source: https://www.youtube.com/watch?v=cucumber-salad
units:
  - motion: chop
    start: "0:08"
    end: "0:40"
    inputs:
      - object: knife
        in_motion: true
      - object: cucumber
        states: [whole, {"on": cutting board}]
    outputs:
      - object: cucumber
        states: [chopped, {"on": cutting board}]
      - object: knife
  - motion: chop
    start: "0:41"
    end: "1:05"
    inputs:
      - object: knife
        in_motion: true
      - object: onion
        states: [whole, {"on": cutting board}]
    outputs:
      - object: onion
        states: [chopped, {"on": cutting board}]
      - object: knife
  - motion: pick-and-place
    start: "1:06"
    end: "1:15"
    inputs:
      - object: cucumber
        in_motion: true
        states: [chopped, {"on": cutting board}]
      - object: mixing bowl
        states: [empty]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber]}]
  - motion: pick-and-place
    start: "1:16"
    end: "1:25"
    inputs:
      - object: onion
        in_motion: true
        states: [chopped, {"on": cutting board}]
      - object: mixing bowl
        states: [{contains: [cucumber]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber, onion]}]
  - motion: pour
    start: "1:26"
    end: "1:35"
    inputs:
      - object: bottle
        in_motion: true
        states: [{contains: [vinegar]}]
      - object: mixing bowl
        states: [{contains: [cucumber, onion]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber, onion, vinegar]}]
  - motion: mix
    start: "1:36"
    end: "2:00"
    inputs:
      - object: salad spoon
        in_motion: true
      - object: mixing bowl
        states: [{contains: [cucumber, onion, vinegar]}]
    outputs:
      - object: cucumber salad
        goal: true
        states: [mixed, {in: mixing bowl}]
      - object: salad spoon
