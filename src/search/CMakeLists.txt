# What every graph search shares: node arena, OPEN/FOCAL/CLOSED, sub-graphs, frontier index, heuristics.
ompl_mgs_add_module(search DEPENDS lattice LIBS nanoflann::nanoflann)
