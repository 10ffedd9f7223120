format: ringcal-dataset/1
poses: p01
