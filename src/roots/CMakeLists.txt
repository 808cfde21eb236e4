# Root selection for MGS: RootSelector interface, workspace attractors (occupancy grid, backward BFS, k-means),
# task-space heuristics.
ompl_mgs_add_module(roots DEPENDS search robot scene)
