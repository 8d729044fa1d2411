[lamp]: 1
