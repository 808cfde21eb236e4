#pragma once
// Private to the scene module: readers and writers of the pieces scene and request files share
// (points, quaternions, poses, solid primitives, joint states).
// Points and quaternions are read as maps {x, y, z[, w]} (MoveIt) or lists [x, y, z[, w]] (robowflex);
// they are written as maps.

#include <ompl_mgs/scene/JointState.h>
#include <ompl_mgs/scene/Pose.h>
#include <ompl_mgs/scene/SolidPrimitive.h>
#include <yaml-cpp/yaml.h>

#include "YamlField.h"

namespace ompl_mgs
{
    Eigen::Vector3d readVector3(const YamlField& field);
    /// Normalised; a zero (or near-zero) quaternion throws.
    Eigen::Quaterniond readQuaternion(const YamlField& field);
    /// Needs position and orientation.
    Pose readPose(const YamlField& field);
    /// Type by name (box, sphere, cylinder, cone, either case) or MoveIt's number (1-4); the dimension
    /// count must match the type and every dimension must be positive.
    SolidPrimitive readSolidPrimitive(const YamlField& field);
    /// A list of poses that must have expectedCount entries (one per shape).
    std::vector<Pose> readPoses(const YamlField& field, std::size_t expectedCount, const char* shapesName);
    /// name[] and position[] of equal length, names unique.
    JointState readJointState(const YamlField& field);

    void emitNumber(YAML::Emitter& out, double value);
    void emitVector3(YAML::Emitter& out, const Eigen::Vector3d& v);
    void emitQuaternion(YAML::Emitter& out, const Eigen::Quaterniond& q);
    void emitPose(YAML::Emitter& out, const Pose& pose);
    void emitSolidPrimitive(YAML::Emitter& out, const SolidPrimitive& primitive);
    void emitJointState(YAML::Emitter& out, const JointState& state);
    void emitHeader(YAML::Emitter& out, const std::string& frameId);
}  // namespace ompl_mgs
