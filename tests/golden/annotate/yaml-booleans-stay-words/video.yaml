video:
  id: lamp
units:
  - motion: turn on
    inputs:
      - object: stove
        states: [off, {on: counter}]
    outputs:
      - object: stove
        states: [on, yes, {on: counter}]
