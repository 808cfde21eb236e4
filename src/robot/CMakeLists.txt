# Robot models from URDF/SRDF: kinematics, Jacobians, collision geometry, differential IK.
find_package(Boost REQUIRED)
ompl_mgs_add_module(robot LIBS fcl ompl_mgs_deps::urdfdom assimp::assimp Boost::boost)
# Forward kinematics and the collision geometry sit in every validity check: let calls inside the library
# bind (and inline) directly instead of through the PLT (nothing here is meant to be interposed).
target_compile_options(ompl_mgs_robot PRIVATE -fno-semantic-interposition)
