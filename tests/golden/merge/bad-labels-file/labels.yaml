objects:
  tongs: tong
stats:
  raw: uncooked
motions: [pour]
