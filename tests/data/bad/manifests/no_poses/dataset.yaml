format: ringcal-dataset/1
target:
  outer_radius: 0.33
  inner_radius: 0.23
