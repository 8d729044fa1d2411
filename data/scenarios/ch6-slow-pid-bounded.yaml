name: ch6-slow-pid-bounded
description: "Ch. 6 slow PID with a finite 512 x 512 image: features leave the view (T8)"
preset: ch6-slow-pid
image:
  bounded: true
