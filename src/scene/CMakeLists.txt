# Scenes and requests (MoveIt YAML), the FCL-backed StateValidityChecker, goals.
ompl_mgs_add_module(scene DEPENDS robot LIBS yaml-cpp fcl)
# The validity checkers' inner loops: calls inside the library bind directly (see src/robot).
target_compile_options(ompl_mgs_scene PRIVATE -fno-semantic-interposition)
