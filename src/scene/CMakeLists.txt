# Scenes and requests (MoveIt YAML), the FCL-backed StateValidityChecker, goals.
ompl_mgs_add_module(scene DEPENDS robot LIBS yaml-cpp fcl)
