video:
  id: fruit-bowl
  source: https://www.youtube.com/watch?v=fruit-bowl
units:
  - motion: pick-and-place
    start: "0:05"
    end: "0:09"
    inputs:
      - object: strawberry
        in_motion: true
        states: [whole]
      - object: mixing bowl
        states: [empty]
    outputs:
      - object: mixing bowl
        states: [{contains: [strawberry]}]
  - motion: pour
    start: "0:10"
    end: "0:15"
    inputs:
      - object: milk
        in_motion: true
        states: [liquid, {in: cup}]
      - object: mixing bowl
        states: [{contains: [strawberry]}]
    outputs:
      - object: mixing bowl
        states: [{contains: [strawberry, milk]}]
