# Desired motions of Example 2 (Sec. 4.2, Fig. 7(a)): three rotations and three translations.
units: {length: mm}
size: 45 mm
motions:
  - {rotation: {axis: [1, 0, 0]}}
  - {rotation: {axis: [0, 1, 0]}}
  - {rotation: {axis: [0, 0, 1]}}
  - {translation: [1, 0, 0]}
  - {translation: [0, 1, 0]}
  - {translation: [0, 0, 1]}
