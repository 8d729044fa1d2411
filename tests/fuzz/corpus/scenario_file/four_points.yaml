name: x
target:
  points: [[0,0,3],[1,0,3],[1,1,3],[0,1,3]]
control:
  integral_limit: 2
  estimator: ransac
