# A field of 10,300 dominoes: a serpentine of 50 rows of 200, joined by half turns of 0.04 m
# radius (rows 0.08 m apart, more than a domino's height, so a falling row never reaches the
# next one).
description: serpentine field, 50 rows of 200 dominoes
path:
  - repeat:
      times: 25
      path:
        - straight: {count: 200}
        - arc: {radius: 0.04, angle: 180}
        - straight: {count: 200}
        - arc: {radius: 0.04, angle: -180}
