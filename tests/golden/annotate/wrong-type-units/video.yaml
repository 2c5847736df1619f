video:
  id: tea
units: pour the tea
