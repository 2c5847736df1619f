video:
  id: pancakes
  title: Banana pancakes
  source: https://www.youtube.com/watch?v=pancakes
units:
  - motion: pour
    start: "0:10"
    end: "0:20"
    inputs:
      - object: milk
        in_motion: true
        states: [liquid, {in: cup}]
      - object: mixing bowel
        states: [empty]
    outputs:
      - object: mixing bowel
        states: [{contians: [milk]}]
  - motion: flip
    start: "1:00"
    end: "1:05"
    inputs:
      - object: pancake
        in_motion: true
        states: [half-cooked, {in: frying pan}]
    outputs:
      - object: pancake
        states: [flipped, {in: frying pan}]
  - motion: cook
    start: "1:10"
    end: "1:40"
    inputs:
      - object: strawbery
        states: [whole]
      - object: pancake
        states: [raw, {in: frying pan}]
    outputs:
      - object: pancake
        states: [half-cooked, {in: frying pan}]
