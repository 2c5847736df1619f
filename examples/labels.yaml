# Reconciliation file for the example subgraphs: a variant label, then the one to use.
objects:
  tongs: tong
