# Multi-Graph Search on the shared search core: sub-graphs, frontier index, merges (paper Algorithms 1 and 3).
ompl_mgs_add_module(mgs DEPENDS search LIBS nanoflann::nanoflann)
