#pragma once
// The OMPL motion validator of a RobotValidityChecker: straight motions (the space's interpolation) checked
// coarse to fine, with whole segments proven free by clearance bounds so the states inside need no check.
//
// A segment between two checked states is free when, for every body the motion moves, its cover's clearance
// at the two ends adds up to more than the most any point of it can move along the segment (the joint steps
// times each joint's reach to the body, docs/scene.md); the same for each self-collision pair with their
// relative motion. Forward kinematics runs once per checked state and serves the checks and the bounds;
// bodies and pairs the motion does not move are checked once, at the end state.
//
// Modes (MotionCheck):
// - Certified (default): valid means every state of the motion is valid. Segments are split below the
//   motion resolution until certified; a motion whose certificate is not found within a budget (a body's
//   cover grazing an obstacle) counts as invalid. The start state is checked too.
// - Sampled: valid means the states at the motion resolution are valid, exactly the answer of OMPL's
//   DiscreteMotionValidator with the same checker (start state assumed valid); certified segments only
//   skip work.
// Threads: checkMotion is const and borrows the checker's scratch sets; nothing is allocated per call once
// the buffers have grown to the longest motion seen.

#include <ompl/base/MotionValidator.h>
#include <ompl_mgs/scene/RobotValidityChecker.h>
#include <ompl_mgs/scene/ValidityOptions.h>

#include <memory>
#include <utility>

namespace ompl_mgs
{
    class RobotMotionValidator : public ompl::base::MotionValidator
    {
      public:
        /// si's state space must be the checker's. A certified segment keeps every body's cover at least
        /// CoverChecker::kMargin from what it could touch.
        RobotMotionValidator(ompl::base::SpaceInformation* si,
                             std::shared_ptr<const RobotValidityChecker> checker,
                             MotionCheck mode = MotionCheck::Certified);

        bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
        /// Walks the motion's states in order; on failure lastValid gets the last valid state at the
        /// resolution before the first invalid one (Certified: before the first segment not certified) and
        /// its fraction of the motion.
        bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                         std::pair<ompl::base::State*, double>& lastValid) const override;

        MotionCheck mode() const { return mode_; }
        const RobotValidityChecker& checker() const { return *checker_; }

        /// Certified mode: segments shorter than this fraction of the motion resolution are not split
        /// further (the motion is then not certified).
        static constexpr double kFinestStep = 1.0 / 256.0;

      private:
        struct Run;
        /// A motion check's state on a borrowed scratch set: buffers ready, the motion's bounds computed.
        Run start(RobotValidityChecker::Scratch& scratch, const ompl::base::State* s1,
                  const ompl::base::State* s2) const;
        std::shared_ptr<const RobotValidityChecker> checker_;
        MotionCheck mode_;
    };
}  // namespace ompl_mgs
