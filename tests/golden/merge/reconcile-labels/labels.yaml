objects:
  tongs: tong
motions:
  pick-and-place: pick and place
