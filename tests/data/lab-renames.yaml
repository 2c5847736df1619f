# The 14 object renames the lab made when it merged the revised subgraphs into the
# course's universal FOON: a final 's' dropped, also from words that are not plurals
# ("garlic press", "drinking glass"). The lab renamed object lines only; applied to both
# sides here, they account for 126 of the 138 units in which the two differ.
objects:
  corn kernels: corn kernel
  drinking glass: drinking glas
  fries: fry
  garlic press: garlic pres
  highball glass: highball glas
  lemon grass: lemon gras
  oats: oat
  pigs in a blanket: pig in a blanket
  ramen: raman
  salad greens: salad green
  scrambled eggs: scrambled egg
  shot glass: shot glas
  sweet potato fries: sweet potato fry
  tongs: tong
