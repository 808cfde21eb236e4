# Discretisation of OMPL state spaces: lattice, motion primitives, lattice state sampler.
ompl_mgs_add_module(lattice)
