preset: ch6-run2
duration: 60
noise: {sigma_pix: 1.5, per_point: true}
