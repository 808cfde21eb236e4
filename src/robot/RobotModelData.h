#pragma once
// Internal: the data of a RobotModel, shared by the files that build it and the files that compute with it.

#include <ompl_mgs/robot/RobotModel.h>
#include <urdf_parser/urdf_parser.h>

#include <boost/property_tree/ptree.hpp>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct RobotModel::Data
    {
        std::string name;
        std::string where;  ///< the URDF file, for messages

        // Links: the root first, then the child link of joint j at index j + 1 (joints are in depth-first
        // order).
        std::vector<std::string> linkNames;
        std::map<std::string, int> linkIndex;
        std::vector<Joint> joints;
        std::map<std::string, int> jointIndex;

        std::vector<std::string> variableNames;
        std::map<std::string, int> variableIndex;
        std::vector<double> lower, upper, maxVelocity;
        std::vector<char> bounded;  ///< finite limits that are not an angle's wrap-around
        std::vector<char> angle;    ///< continuous joints and planar theta: SO2 in a state space

        // Mimic joints resolved to the variable they finally follow: value = multiplier * q[source] + offset.
        std::vector<int> mimicSource;
        std::vector<double> mimicMultiplier, mimicOffset;

        std::vector<char> axisIsZ;                 ///< per joint: axis exactly (0, 0, 1), for a faster FK
        std::vector<std::vector<int>> pathJoints;  ///< per link: the joints from the root down to it
        std::vector<std::vector<LinkGeometry>> geometry;
        // Sphere covers, parallel to geometry; built by the first RobotModel::cover() call.
        mutable std::once_flag coversBuilt;
        mutable std::vector<std::vector<BodyCover>> covers;
        std::map<std::string, PlanningGroup> groups;

        std::vector<std::pair<int, int>> selfCollisionPairs;
        std::vector<char> selfCollisionMatrix;  ///< linkCount x linkCount, symmetric

        int jointChildLink(int j) const { return j + 1; }
    };

    /// Reads and checks the SRDF text and stores its groups and disabled pairs into data (srdfWhere names the
    /// file). Returns the disabled link pairs (a < b).
    std::vector<std::pair<int, int>> readSrdf(const std::string& srdfXml, const std::string& srdfWhere,
                                              RobotModel::Data& data);

    /// Reads the <collision> elements of every link (box, cylinder, sphere, capsule, mesh) from the URDF
    /// text. Also checks the numbers of joints and returns the URDF text without <visual>/<collision>
    /// elements, which is what urdfdom gets (it does not know capsules).
    struct UrdfPreRead
    {
        std::map<std::string, std::vector<LinkGeometry>> geometry;
        std::string kinematicXml;
    };
    UrdfPreRead preReadUrdf(const std::string& urdfXml, const std::string& where,
                            const PackageResolver& packages, const std::string& baseDir);
    /// urdfdom's model of the pre-read text; what urdfdom reports goes into the InputError it throws when
    /// it refuses the text, not to the console.
    urdf::ModelInterfaceSharedPtr parseKinematics(const std::string& kinematicXml, const std::string& where);

    /// Parses URDF or SRDF text (where names it in messages) into a tree with a <robot> element, after
    /// refusing nesting deeper than a robot description has. @throws InputError
    boost::property_tree::ptree readRobotXml(const std::string& xml, const std::string& where);

    /// Computes the enabled self-collision pairs of data (adjacency, disabled pairs and, without an SRDF, the
    /// sampling rules) and fills data.selfCollisionPairs / selfCollisionMatrix.
    void computeSelfCollisionPairs(const RobotModel& model, RobotModel::Data& data,
                                   const std::vector<std::pair<int, int>>& disabled, bool haveSrdf);

    /// Parses a whitespace-separated list of exactly n finite doubles; throws InputError(where, ...)
    /// otherwise.
    void parseDoubles(const std::string& text, std::size_t n, double* out, const std::string& where);
    /// Parses one finite double.
    double parseDouble(const std::string& text, const std::string& where);
}  // namespace ompl_mgs
