# Reconciliation file of the corpus: a variant label, then the one to use (foon-merge --labels).
objects:
  tomatoes: tomato
  strawberries: strawberry
  tongs: tong
