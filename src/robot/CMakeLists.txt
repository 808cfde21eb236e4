# Robot models from URDF/SRDF: kinematics, Jacobians, collision geometry, differential IK.
find_package(Boost REQUIRED)
ompl_mgs_add_module(robot LIBS fcl ompl_mgs_deps::urdfdom assimp::assimp Boost::boost)
