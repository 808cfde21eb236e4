# The paper's scenarios as generated MotionBenchMaker folders (scenes, queries, grids).
ompl_mgs_add_module(scenarios DEPENDS scene robot)
