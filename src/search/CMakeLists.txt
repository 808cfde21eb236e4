# What every lattice search shares: node table, graph, records, queues, lazy edges, heuristics.
ompl_mgs_add_module(search DEPENDS lattice)
