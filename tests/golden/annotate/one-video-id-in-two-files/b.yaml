video:
  id: tea
  source: https://example.org/another-tea
units:
  - motion: pour
    start: "0:10"
    end: "0:20"
    inputs:
      - object: kettle
        in_motion: true
        states: [{contains: [water]}]
      - object: cup
        states: [empty]
    outputs:
      - object: cup
        states: [{contains: [water]}]
      - object: kettle
        states: [empty]
