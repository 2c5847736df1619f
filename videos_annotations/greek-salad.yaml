# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: greek-salad
  title: Classic Greek salad
  source: https://www.youtube.com/watch?v=greek-salad
units:
  - motion: chop
    start: "0:10"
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
    end: "1:10"
    inputs:
      - object: knife
        in_motion: true
      - object: tomatoes
        states: [whole, {"on": cutting board}]
    outputs:
      - object: tomatoes
        states: [chopped, {"on": cutting board}]
      - object: knife
  - motion: chop
    start: "1:11"
    end: "1:40"
    inputs:
      - object: knife
        in_motion: true
      - object: onion
        states: [whole, {"on": cutting board}]
    outputs:
      - object: onion
        states: [chopped, {"on": cutting board}]
      - object: knife
  - motion: chop
    start: "1:41"
    end: "2:10"
    inputs:
      - object: knife
        in_motion: true
      - object: green pepper
        states: [whole, {"on": cutting board}]
    outputs:
      - object: green pepper
        states: [chopped, {"on": cutting board}]
      - object: knife
  - motion: pick-and-place
    start: "2:11"
    end: "2:20"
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
    start: "2:21"
    end: "2:30"
    inputs:
      - object: tomatoes
        in_motion: true
        states: [chopped, {"on": cutting board}]
      - object: mixing bowl
        states: [{contains: [cucumber]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber, tomato]}]
  - motion: pick-and-place
    start: "2:31"
    end: "2:40"
    inputs:
      - object: onion
        in_motion: true
        states: [chopped, {"on": cutting board}]
      - object: mixing bowl
        states: [{contains: [cucumber, tomato]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion]}]
  - motion: pick-and-place
    start: "2:41"
    end: "2:50"
    inputs:
      - object: green pepper
        in_motion: true
        states: [chopped, {"on": cutting board}]
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion, green pepper]}]
  - motion: sprinkle
    start: "2:51"
    end: "3:05"
    inputs:
      - object: feta cheese
        in_motion: true
        states: [crumbled, {in: package}]
      - object: black olive
        in_motion: true
        states: [whole, {in: jar}]
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion, green pepper]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion, green pepper, feta cheese, black olive]}]
  - motion: pour
    start: "3:06"
    end: "3:20"
    inputs:
      - object: bottle
        in_motion: true
        states: [{contains: [olive oil]}]
      - object: lemon
        in_motion: true
        states: [squeezed]
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion, green pepper, feta cheese, black olive]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion, green pepper, feta cheese, black olive, olive oil, lemon juice]}]
  - motion: mix
    start: "3:21"
    end: "4:00"
    inputs:
      - object: salad spoon
        in_motion: true
      - object: mixing bowl
        states: [{contains: [cucumber, tomato, onion, green pepper, feta cheese, black olive, olive oil, lemon juice]}]
    outputs:
      - object: greek salad
        goal: true
        states: [mixed, {contains: [cucumber, tomato, onion, green pepper, feta cheese, black olive, olive oil, lemon juice]}, {in: mixing bowl}]
      - object: salad spoon
