# An input whose states differ from those the unit before left it in: a warning, marked on
# that object's node.
video:
  id: warnings
  source: clips/omelette.mp4
units:
  - motion: crack
    start: "0:12"
    end: "0:41"
    inputs:
      - object: egg
        states: [whole]
    outputs:
      - object: egg
        states: [cracked, {in: bowl}]
  - motion: whisk
    start: "0:45.5"
    inputs:
      - object: egg
        states: [whole, {in: bowl}]
    outputs:
      - object: egg
        states: [beaten, {in: bowl}]
