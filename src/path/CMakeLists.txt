# Path post-processing: deterministic shortcutting, time parameterisation, the paper's cost, fine re-check.
ompl_mgs_add_module(path DEPENDS robot)
