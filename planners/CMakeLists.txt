# The OMPL Planner subclasses (headers in include/ompl_mgs/planners) and the planner registry.
ompl_mgs_add_module(planners DEPENDS search mgs roots)
