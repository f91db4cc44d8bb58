# Growing dominoes: each 1.2 times the size of the one before (Whitehead's classic
# demonstration grew them by about 1.5); the gap grows with them (s = 1.8 of the falling one).
# Eight, not more: k_n is per particle whatever its size, so the static floor overlap grows
# with the mass (size^3) and a domino 7 times the first sinks past the blow-up bound.
description: 8 dominoes, each 1.2 times the last
path:
  - straight: {count: 8, growth: 1.2}
