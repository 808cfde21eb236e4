#include <ompl_mgs/robot/FastKinematics.h>

#include <cmath>

#include "JointFrames.h"

namespace ompl_mgs
{
    FastKinematics::FastKinematics(const RobotModel& model)
    {
        for (std::size_t j = 0; j < model.jointCount(); ++j)
        {
            const Joint& joint = model.joint(j);
            Step step;
            step.type = joint.type;
            step.parent = joint.parentLink;
            step.child = joint.childLink;
            step.rotation = joint.origin.linear();
            step.translation = joint.origin.translation();
            step.axis = joint.axis;
            step.axisZ = joint.axis == Eigen::Vector3d::UnitZ();
            step.multiplier = 1.0;
            step.offset = 0.0;
            step.variable = joint.firstVariable;
            // Mimic chains compose to one source variable: value = multiplier * q + offset.
            const Joint* source = &joint;
            for (std::size_t hops = 0; source->mimicJoint >= 0 && hops <= model.jointCount(); ++hops)
            {
                step.offset = step.multiplier * source->mimicOffset + step.offset;
                step.multiplier *= source->mimicMultiplier;
                source = &model.joint(static_cast<std::size_t>(source->mimicJoint));
            }
            if (source != &joint)
                step.variable = source->firstVariable;
            steps_.push_back(step);
        }
    }

    void FastKinematics::compute(const double* q, Eigen::Isometry3d* out) const
    {
        out[0].setIdentity();
        for (const Step& step : steps_)
        {
            const Eigen::Isometry3d& parent = out[step.parent];
            Eigen::Isometry3d& child = out[step.child];
            const Eigen::Matrix3d frame = parent.linear() * step.rotation;
            child.translation() = parent.linear() * step.translation + parent.translation();
            switch (step.type)
            {
                case JointType::Fixed:
                    child.linear() = frame;
                    break;
                case JointType::Revolute:
                case JointType::Continuous:
                {
                    double s, c;
                    fastSinCos(step.multiplier * q[step.variable] + step.offset, s, c);
                    if (step.axisZ)
                    {
                        child.linear().col(0) = c * frame.col(0) + s * frame.col(1);
                        child.linear().col(1) = c * frame.col(1) - s * frame.col(0);
                        child.linear().col(2) = frame.col(2);
                    }
                    else
                    {
                        // Rodrigues: R = I + s K + (1 - c) K^2 for the unit axis k.
                        Eigen::Matrix3d k;
                        k << 0, -step.axis.z(), step.axis.y(), step.axis.z(), 0, -step.axis.x(),
                            -step.axis.y(), step.axis.x(), 0;
                        child.linear() = frame * (Eigen::Matrix3d::Identity() + s * k + (1.0 - c) * (k * k));
                    }
                    break;
                }
                case JointType::Prismatic:
                    child.linear() = frame;
                    child.translation() +=
                        frame * (step.axis * (step.multiplier * q[step.variable] + step.offset));
                    break;
                case JointType::Planar:
                {
                    // Same plane basis as RobotModel (x and y of a z normal).
                    const Eigen::Vector3d& n = step.axis;
                    Eigen::Vector3d u, v;
                    detail::planeBasis(n, u, v);
                    const double* p = q + step.variable;
                    child.translation() += frame * (p[0] * u + p[1] * v);
                    child.linear() = frame * Eigen::AngleAxisd(p[2], n).toRotationMatrix();
                    break;
                }
                case JointType::Floating:
                {
                    const double* p = q + step.variable;
                    child.translation() += frame * Eigen::Vector3d(p[0], p[1], p[2]);
                    child.linear() = frame * detail::floatingRotation(p);
                    break;
                }
            }
        }
    }
}  // namespace ompl_mgs
