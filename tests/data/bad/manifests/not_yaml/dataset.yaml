format: ringcal-dataset/1
poses: [ {id: p01, image: image.png
