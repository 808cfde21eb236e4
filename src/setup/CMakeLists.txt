# Planner set-up for robot problems (task-space provider, workspace roots), shared by mgs_plan and mgs_benchmark.
ompl_mgs_add_module(setup DEPENDS planners scene roots)
