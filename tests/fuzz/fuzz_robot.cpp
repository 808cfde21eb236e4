// libFuzzer target: the URDF + SRDF loader (RobotModel::fromStrings: the pre-read, urdfdom, the kinematic
// tree, groups, disabled pairs and self-collision pairs). An input is a URDF, optionally followed by a line
// "---SRDF---" and an SRDF. Meshes resolve against tests/robot/urdf_corpus (relative paths) and robots/panda
// (package://panda).

#include <ompl_mgs/robot/RobotModel.h>

#include <vector>

#include "FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_mgs_fuzz::run(data, size,
                              [](const std::string& input)
                              {
                                  const std::string marker = "\n---SRDF---\n";
                                  const std::size_t split = input.find(marker);
                                  const std::string urdf = input.substr(0, split);
                                  // Without an SRDF the loader samples 2000 configurations for the
                                  // self-collision pairs: a fixed cost per robot, not parsing; an empty SRDF
                                  // keeps every execution about the input.
                                  const std::string srdf = split == std::string::npos
                                                               ? "<robot name=\"fuzz\"/>"
                                                               : input.substr(split + marker.size());
                                  ompl_mgs::PackageResolver packages;
                                  packages.useRosPackagePath(false);
                                  packages.addPackage("panda", OMPL_MGS_FUZZ_PANDA_DIR);
                                  const auto model = ompl_mgs::RobotModel::fromStrings(
                                      urdf, srdf, packages, OMPL_MGS_FUZZ_MESH_DIR);
                                  // What a loaded model must do: FK at its default positions.
                                  std::vector<Eigen::Isometry3d> poses(model->linkCount());
                                  const std::vector<double> q = model->defaultPositions();
                                  model->forwardKinematics(q.data(), poses.data());
                              });
}
