seabed: {type: image, image: textures/gravel.png, image_size_m: 0.6, max_image_mpixel: 64}
