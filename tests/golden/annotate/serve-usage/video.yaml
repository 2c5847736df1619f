video:
  id: tea
units:
  - motion: look
    inputs:
      - object: cup
        states: [empty]
    outputs:
      - object: cup
        states: [empty]
