#include <ompl_mgs/InputError.h>
#include <ompl_mgs/InputFile.h>
#include <ompl_mgs/robot/RobotModel.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "RobotModelData.h"

namespace ompl_mgs
{
    namespace
    {
        std::string readFile(const std::string& path, const std::string& what)
        {
            return readInputFile(path, what + " file");  // regular files of sane size only
        }

        JointType jointType(const urdf::Joint& joint, const std::string& where)
        {
            switch (joint.type)
            {
                case urdf::Joint::REVOLUTE:
                    return JointType::Revolute;
                case urdf::Joint::CONTINUOUS:
                    return JointType::Continuous;
                case urdf::Joint::PRISMATIC:
                    return JointType::Prismatic;
                case urdf::Joint::FIXED:
                    return JointType::Fixed;
                case urdf::Joint::PLANAR:
                    return JointType::Planar;
                case urdf::Joint::FLOATING:
                    return JointType::Floating;
                default:
                    throw InputError(where, "unknown joint type");
            }
        }

        void addVariable(RobotModel::Data& d, const std::string& name, double lower, double upper,
                         double velocity, bool angle)
        {
            d.variableIndex[name] = static_cast<int>(d.variableNames.size());
            d.variableNames.push_back(name);
            d.lower.push_back(lower);
            d.upper.push_back(upper);
            d.maxVelocity.push_back(velocity);
            d.angle.push_back(angle);
            d.bounded.push_back(!angle && std::isfinite(lower) && std::isfinite(upper));
        }

        /// Depth-first from the root: joints get indices parents-first, and child link of joint j is link j
        /// + 1.
        void addSubtree(const urdf::ModelInterface& urdfModel, const urdf::Link& link, int linkIndex,
                        RobotModel::Data& d, std::vector<const urdf::Joint*>& urdfJoints)
        {
            std::vector<urdf::JointSharedPtr> children = link.child_joints;
            std::sort(children.begin(), children.end(),
                      [](const urdf::JointSharedPtr& a, const urdf::JointSharedPtr& b)
                      { return a->name < b->name; });
            for (const urdf::JointSharedPtr& uj : children)
            {
                const std::string where = d.where + ": joint '" + uj->name + "'";
                Joint joint;
                joint.name = uj->name;
                joint.type = jointType(*uj, where);
                joint.parentLink = linkIndex;
                joint.childLink = static_cast<int>(d.joints.size()) + 1;
                const urdf::Pose& pose = uj->parent_to_joint_origin_transform;
                joint.origin = Eigen::Isometry3d::Identity();
                joint.origin.translation() =
                    Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
                Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
                joint.origin.linear() = q.normalized().toRotationMatrix();
                joint.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
                if (joint.type != JointType::Fixed && joint.type != JointType::Floating)
                {
                    if (!(joint.axis.norm() > 0))
                        throw InputError(where + " axis", "axis is zero");
                    joint.axis.normalize();
                }
                joint.firstVariable = -1;
                joint.variableCount = 0;
                if (uj->mimic)
                {
                    if (joint.type != JointType::Revolute && joint.type != JointType::Continuous &&
                        joint.type != JointType::Prismatic)
                        throw InputError(where + " mimic",
                                         "only revolute, continuous and prismatic joints mimic");
                    joint.mimicMultiplier = uj->mimic->multiplier;
                    joint.mimicOffset = uj->mimic->offset;
                    // resolved to an index once every joint is known
                    joint.mimicJoint = -2;
                    d.mimicSource.push_back(-1);
                }
                else
                    d.mimicSource.push_back(-1);

                const double inf = std::numeric_limits<double>::infinity();
                const double velocity = uj->limits ? uj->limits->velocity : 0.0;
                if (velocity < 0)
                    throw InputError(where + " limit velocity", "must not be negative");
                const bool hasOwnVariables = joint.mimicJoint == -1;
                if (hasOwnVariables)
                    joint.firstVariable = static_cast<int>(d.variableNames.size());
                switch (joint.type)
                {
                    case JointType::Revolute:
                    case JointType::Prismatic:
                        if (!uj->limits)
                            throw InputError(where, "needs <limit lower upper>");
                        if (!(uj->limits->lower <= uj->limits->upper))
                            throw InputError(where + " limit", "lower is above upper");
                        if (hasOwnVariables)
                            addVariable(d, joint.name, uj->limits->lower, uj->limits->upper, velocity, false);
                        break;
                    case JointType::Continuous:
                        if (hasOwnVariables)
                            addVariable(d, joint.name, -M_PI, M_PI, velocity, true);
                        break;
                    case JointType::Planar:
                    {
                        const bool limited = uj->limits && uj->limits->lower < uj->limits->upper;
                        const double lo = limited ? uj->limits->lower : -inf;
                        const double hi = limited ? uj->limits->upper : inf;
                        addVariable(d, joint.name + "/x", lo, hi, velocity, false);
                        addVariable(d, joint.name + "/y", lo, hi, velocity, false);
                        addVariable(d, joint.name + "/theta", -M_PI, M_PI, velocity, true);
                        break;
                    }
                    case JointType::Floating:
                        for (const char* c : {"trans_x", "trans_y", "trans_z"})
                            addVariable(d, joint.name + "/" + c, -inf, inf, velocity, false);
                        for (const char* c : {"rot_x", "rot_y", "rot_z", "rot_w"})
                            addVariable(d, joint.name + "/" + c, -1.0, 1.0, velocity, false);
                        // quaternion components are bounded in value but are not independent coordinates
                        for (std::size_t i = d.bounded.size() - 4; i < d.bounded.size(); ++i)
                            d.bounded[i] = false;
                        break;
                    case JointType::Fixed:
                        break;
                }
                if (hasOwnVariables)
                    joint.variableCount = static_cast<int>(d.variableNames.size()) - joint.firstVariable;
                if (joint.variableCount == 0)
                    joint.firstVariable = -1;

                d.jointIndex[joint.name] = static_cast<int>(d.joints.size());
                d.joints.push_back(joint);
                urdfJoints.push_back(uj.get());
                const urdf::LinkConstSharedPtr child = urdfModel.getLink(uj->child_link_name);
                if (!child)
                    throw InputError(where, "child link not found");
                if (d.linkIndex.count(child->name) != 0)
                    throw InputError(where, "link '" + child->name + "' reached twice");
                d.linkIndex[child->name] = joint.childLink;
                d.linkNames.push_back(child->name);
                addSubtree(urdfModel, *child, joint.childLink, d, urdfJoints);
            }
        }

        void resolveMimics(RobotModel::Data& d, const std::vector<const urdf::Joint*>& urdfJoints)
        {
            d.mimicMultiplier.assign(d.joints.size(), 1.0);
            d.mimicOffset.assign(d.joints.size(), 0.0);
            for (std::size_t j = 0; j < d.joints.size(); ++j)
            {
                if (d.joints[j].mimicJoint != -2)
                    continue;
                const std::string where = d.where + ": joint '" + d.joints[j].name + "' mimic";
                const auto it = d.jointIndex.find(urdfJoints[j]->mimic->joint_name);
                if (it == d.jointIndex.end())
                    throw InputError(where, "unknown joint '" + urdfJoints[j]->mimic->joint_name + "'");
                d.joints[j].mimicJoint = it->second;
            }
            for (std::size_t j = 0; j < d.joints.size(); ++j)
            {
                if (d.joints[j].mimicJoint < 0)
                    continue;
                // Follow mimic of mimic down to a joint with its own variable: q = m * q_src + o composes.
                double multiplier = 1.0, offset = 0.0;
                int current = static_cast<int>(j);
                std::size_t steps = 0;
                while (d.joints[current].mimicJoint >= 0)
                {
                    if (++steps > d.joints.size())
                        throw InputError(d.where + ": joint '" + d.joints[j].name + "' mimic", "mimic cycle");
                    offset = multiplier * d.joints[current].mimicOffset + offset;
                    multiplier *= d.joints[current].mimicMultiplier;
                    current = d.joints[current].mimicJoint;
                }
                const Joint& source = d.joints[current];
                if (source.variableCount != 1)
                    throw InputError(d.where + ": joint '" + d.joints[j].name + "' mimic",
                                     "mimicked joint '" + source.name + "' must have one variable");
                d.mimicSource[j] = source.firstVariable;
                d.mimicMultiplier[j] = multiplier;
                d.mimicOffset[j] = offset;
            }
        }
    }  // namespace

    RobotModel::RobotModel(std::unique_ptr<Data> data) : d_(std::move(data)) {}

    RobotModel::~RobotModel() = default;

    namespace
    {
        std::shared_ptr<const RobotModel> build(const std::string& urdfXml, const std::string& srdfXml,
                                                const PackageResolver& packages, const std::string& baseDir,
                                                const std::string& urdfWhere, const std::string& srdfWhere)
        {
            UrdfPreRead pre = preReadUrdf(urdfXml, urdfWhere, packages, baseDir);
            const urdf::ModelInterfaceSharedPtr urdfModel = parseKinematics(pre.kinematicXml, urdfWhere);

            auto data = std::make_unique<RobotModel::Data>();
            RobotModel::Data& d = *data;
            d.name = urdfModel->getName();
            d.where = urdfWhere;
            const urdf::Link& root = *urdfModel->getRoot();
            d.linkNames.push_back(root.name);
            d.linkIndex[root.name] = 0;
            std::vector<const urdf::Joint*> urdfJoints;
            addSubtree(*urdfModel, root, 0, d, urdfJoints);
            if (d.linkNames.size() != urdfModel->links_.size())
                throw InputError(urdfWhere,
                                 "some links are not connected to the root link '" + root.name + "'");
            resolveMimics(d, urdfJoints);

            for (const Joint& joint : d.joints)
                d.axisIsZ.push_back(joint.axis == Eigen::Vector3d::UnitZ());
            d.pathJoints.resize(d.linkNames.size());
            for (std::size_t j = 0; j < d.joints.size(); ++j)
            {
                const Joint& joint = d.joints[j];
                d.pathJoints[joint.childLink] = d.pathJoints[joint.parentLink];
                d.pathJoints[joint.childLink].push_back(static_cast<int>(j));
            }
            d.geometry.resize(d.linkNames.size());
            for (auto& [linkName, shapes] : pre.geometry)
            {
                // The pre-read and urdfdom parse the same text; should they ever read a name differently, say
                // so.
                const auto link = d.linkIndex.find(linkName);
                if (link == d.linkIndex.end())
                    throw InputError(urdfWhere + ": link '" + linkName + "'",
                                     "urdfdom reads this link's name differently");
                d.geometry[static_cast<std::size_t>(link->second)] = std::move(shapes);
            }
            std::vector<std::pair<int, int>> disabled;
            if (!srdfXml.empty())
                disabled = readSrdf(srdfXml, srdfWhere, d);
            auto model = std::make_shared<RobotModel>(std::move(data));
            // The pair computation runs FK on the finished model; it only adds the pair lists.
            RobotModel::Data& modelData = const_cast<RobotModel::Data&>(model->data());
            computeSelfCollisionPairs(*model, modelData, disabled, !srdfXml.empty());
            return model;
        }
    }  // namespace

    std::shared_ptr<const RobotModel> RobotModel::load(const std::string& urdfPath,
                                                       const std::string& srdfPath,
                                                       const PackageResolver& packages)
    {
        const std::string urdf = readFile(urdfPath, "URDF");
        const std::string srdf = srdfPath.empty() ? std::string() : readFile(srdfPath, "SRDF");
        if (!srdfPath.empty() && srdf.empty())
            throw InputError(srdfPath, "SRDF file is empty");
        const std::string baseDir = std::filesystem::path(urdfPath).parent_path().string();
        return build(urdf, srdf, packages, baseDir.empty() ? "." : baseDir, urdfPath, srdfPath);
    }

    std::shared_ptr<const RobotModel> RobotModel::fromStrings(const std::string& urdfXml,
                                                              const std::string& srdfXml,
                                                              const PackageResolver& packages,
                                                              const std::string& baseDir)
    {
        return build(urdfXml, srdfXml, packages, baseDir, "URDF text", "SRDF text");
    }

    const RobotModel::Data& RobotModel::data() const
    {
        return *d_;
    }

    const std::string& RobotModel::name() const
    {
        return d_->name;
    }

    std::size_t RobotModel::variableCount() const
    {
        return d_->variableNames.size();
    }

    const std::vector<std::string>& RobotModel::variableNames() const
    {
        return d_->variableNames;
    }

    int RobotModel::variableIndex(const std::string& name) const
    {
        const auto it = d_->variableIndex.find(name);
        return it == d_->variableIndex.end() ? -1 : it->second;
    }

    double RobotModel::variableLower(std::size_t i) const
    {
        return d_->lower.at(i);
    }

    double RobotModel::variableUpper(std::size_t i) const
    {
        return d_->upper.at(i);
    }

    bool RobotModel::variableBounded(std::size_t i) const
    {
        return d_->bounded.at(i) != 0;
    }

    bool RobotModel::variableIsAngle(std::size_t i) const
    {
        return d_->angle.at(i) != 0;
    }

    double RobotModel::maxVelocity(std::size_t i) const
    {
        return d_->maxVelocity.at(i);
    }

    std::vector<double> RobotModel::defaultPositions() const
    {
        std::vector<double> positions(variableCount(), 0.0);
        for (std::size_t i = 0; i < positions.size(); ++i)
            positions[i] = std::min(std::max(0.0, d_->lower[i]), d_->upper[i]);
        for (const Joint& joint : d_->joints)
            if (joint.type == JointType::Floating && joint.variableCount == 7)
                positions[joint.firstVariable + 6] = 1.0;  // identity quaternion
        return positions;
    }

    std::size_t RobotModel::linkCount() const
    {
        return d_->linkNames.size();
    }

    const std::string& RobotModel::linkName(std::size_t i) const
    {
        return d_->linkNames.at(i);
    }

    int RobotModel::linkIndex(const std::string& name) const
    {
        const auto it = d_->linkIndex.find(name);
        return it == d_->linkIndex.end() ? -1 : it->second;
    }

    int RobotModel::parentJointOfLink(std::size_t link) const
    {
        return static_cast<int>(link) - 1;
    }

    std::size_t RobotModel::jointCount() const
    {
        return d_->joints.size();
    }

    const Joint& RobotModel::joint(std::size_t i) const
    {
        return d_->joints.at(i);
    }

    int RobotModel::jointIndex(const std::string& name) const
    {
        const auto it = d_->jointIndex.find(name);
        return it == d_->jointIndex.end() ? -1 : it->second;
    }

    bool RobotModel::hasGroup(const std::string& name) const
    {
        return d_->groups.count(name) != 0;
    }

    const PlanningGroup& RobotModel::group(const std::string& name) const
    {
        const auto it = d_->groups.find(name);
        if (it == d_->groups.end())
        {
            std::string known;
            for (const auto& [groupName, group] : d_->groups)
                known += (known.empty() ? "" : ", ") + groupName;
            throw InputError("group '" + name + "'", "unknown planning group of robot '" + d_->name +
                                                         "' (known: " + (known.empty() ? "none" : known) +
                                                         ")");
        }
        return it->second;
    }

    std::vector<std::string> RobotModel::groupNames() const
    {
        std::vector<std::string> names;
        for (const auto& [name, group] : d_->groups)
            names.push_back(name);
        return names;
    }

    const std::vector<LinkGeometry>& RobotModel::collisionGeometry(std::size_t link) const
    {
        return d_->geometry.at(link);
    }

    const BodyCover& RobotModel::cover(std::size_t link, std::size_t shape) const
    {
        // One robot's covers serve every validity checker of every query (and PRM's thread): built once.
        std::call_once(d_->coversBuilt,
                       [this]
                       {
                           // Built aside and moved in: should a cover throw, the next call starts afresh.
                           std::vector<std::vector<BodyCover>> covers(d_->geometry.size());
                           for (std::size_t l = 0; l < d_->geometry.size(); ++l)
                               for (const LinkGeometry& g : d_->geometry[l])
                                   covers[l].push_back(computeBodyCover(*g.geometry));
                           d_->covers = std::move(covers);
                       });
        return d_->covers.at(link).at(shape);
    }

    const std::vector<std::pair<int, int>>& RobotModel::selfCollisionPairs() const
    {
        return d_->selfCollisionPairs;
    }

    bool RobotModel::selfCollisionEnabled(int linkA, int linkB) const
    {
        const int n = static_cast<int>(linkCount());
        if (linkA < 0 || linkB < 0 || linkA >= n || linkB >= n)
            return false;
        return d_->selfCollisionMatrix[static_cast<std::size_t>(linkA) * n + linkB] != 0;
    }

    double RobotModel::reachRadius(const std::string& groupTipLink) const
    {
        const int tip = linkIndex(groupTipLink);
        if (tip < 0)
            throw InputError("link '" + groupTipLink + "'", "unknown link of robot '" + d_->name + "'");
        // Links attached after the tip (hand, fingers) move with it, so they count too.
        std::vector<char> inSubtree(linkCount(), 0);
        inSubtree[tip] = 1;
        for (const Joint& joint : d_->joints)
            if (inSubtree[joint.parentLink])
                inSubtree[joint.childLink] = 1;

        double reach = 0.0;
        for (std::size_t link = 0; link < linkCount(); ++link)
        {
            if (!inSubtree[link])
                continue;
            // Until the first rotating joint every frame keeps its orientation, so translations add up
            // exactly in a box; after it, only the lengths add up (triangle inequality).
            Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
            Eigen::Vector3d boxLow = Eigen::Vector3d::Zero(), boxHigh = Eigen::Vector3d::Zero();
            bool rotated = false;
            double length = 0.0;
            for (int j : d_->pathJoints[link])
            {
                const Joint& joint = d_->joints[j];
                const Eigen::Vector3d offset = rotation * joint.origin.translation();
                if (rotated)
                    length += offset.norm();
                else
                {
                    boxLow += offset;
                    boxHigh += offset;
                    rotation = rotation * joint.origin.linear();
                }
                if (joint.type == JointType::Prismatic)
                {
                    const int v = joint.mimicJoint >= 0 ? d_->mimicSource[j] : joint.firstVariable;
                    const double m = joint.mimicJoint >= 0 ? d_->mimicMultiplier[j] : 1.0;
                    const double o = joint.mimicJoint >= 0 ? d_->mimicOffset[j] : 0.0;
                    const double a = m * d_->lower[v] + o, b = m * d_->upper[v] + o;
                    const double lo = std::min(a, b), hi = std::max(a, b);
                    if (rotated)
                        length += std::max(std::abs(lo), std::abs(hi));
                    else
                    {
                        const Eigen::Vector3d axis = rotation * joint.axis;
                        boxLow += (axis * lo).cwiseMin(axis * hi);
                        boxHigh += (axis * lo).cwiseMax(axis * hi);
                    }
                }
                else if (joint.type == JointType::Planar || joint.type == JointType::Floating)
                {
                    const int v = joint.firstVariable;
                    const double extent = std::max({std::abs(d_->lower[v]), std::abs(d_->upper[v]),
                                                    std::abs(d_->lower[v + 1]), std::abs(d_->upper[v + 1])});
                    length += joint.type == JointType::Floating ? std::numeric_limits<double>::infinity()
                                                                : std::sqrt(2.0) * extent;
                    rotated = true;
                }
                else if (joint.type == JointType::Revolute || joint.type == JointType::Continuous)
                    rotated = true;
            }
            const Eigen::Vector3d corner = boxLow.cwiseAbs().cwiseMax(boxHigh.cwiseAbs());
            reach = std::max(reach, corner.norm() + length);
        }
        return reach;
    }
}  // namespace ompl_mgs
