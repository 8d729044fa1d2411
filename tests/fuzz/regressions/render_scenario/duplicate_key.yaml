lamp: {level_percent: 50, level_percent: 60}
