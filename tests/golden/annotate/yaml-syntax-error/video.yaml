video:
  id: tea
units:
  - motion: pour
    inputs: [{object: cup}

