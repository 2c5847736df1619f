video:
  id: ok
  title: Sliced onion
  source: https://example.org/ok
units: []
