#pragma once
// Robots for the roots tests: the shipped Panda and planar arm URDFs with small inline SRDFs.

#include <ompl_mgs/robot/RobotModel.h>
#include <ompl_mgs/roots/WorkspaceKMeans.h>

#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace roots_test
{
    inline std::string readText(const std::string& path)
    {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    inline std::shared_ptr<const ompl_mgs::RobotModel> panda()
    {
        const std::string dir = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/panda";
        const std::string srdf = R"(<robot name="panda">
  <group name="panda_arm"><chain base_link="panda_link0" tip_link="panda_hand"/></group>
  <disable_collisions link1="panda_link5" link2="panda_link7" reason="Default"/>
</robot>)";
        return ompl_mgs::RobotModel::fromStrings(readText(dir + "/panda.urdf"), srdf,
                                                 ompl_mgs::PackageResolver(), dir);
    }

    inline std::shared_ptr<const ompl_mgs::RobotModel> planarArm()
    {
        const std::string dir = std::string(OMPL_MGS_SOURCE_DIR) + "/robots/planar_arm";
        const std::string srdf = R"(<robot name="planar_arm">
  <group name="arm"><chain base_link="base_link" tip_link="tip"/></group>
</robot>)";
        return ompl_mgs::RobotModel::fromStrings(readText(dir + "/planar_arm.urdf"), srdf,
                                                 ompl_mgs::PackageResolver(), dir);
    }

    /// Full positions: defaults, with the group's variables drawn uniformly inside their limits.
    inline std::vector<double> randomPositions(const ompl_mgs::RobotModel& model,
                                               const ompl_mgs::PlanningGroup& group, std::mt19937& rng)
    {
        std::vector<double> q = model.defaultPositions();
        for (int v : group.variables)
        {
            const std::size_t i = static_cast<std::size_t>(v);
            const double u = ompl_mgs::uniformUnit(rng);
            q[i] = model.variableLower(i) + u * (model.variableUpper(i) - model.variableLower(i));
        }
        return q;
    }
}  // namespace roots_test
