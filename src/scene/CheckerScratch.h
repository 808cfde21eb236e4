#pragma once
// Internal to the scene module: the per-thread working memory of RobotValidityChecker (and of the motion
// validator, which borrows it). Sized when made, reused by every check.

#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>
#include <ompl/base/StateSpace.h>
#include <ompl_mgs/scene/RobotValidityChecker.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "CounterSet.h"
#include "CoverChecker.h"

namespace ompl_mgs
{
    /// Buffers of one motion check (RobotMotionValidator).
    struct MotionWork
    {
        /// A segment [t0, t1] of the motion between evaluated states (records r0, r1); sample indices i0,
        /// i1 of the motion resolution's states, or -1 below the resolution.
        struct Interval
        {
            double t0, t1;
            int r0, r1;
            int i0, i1;
        };

        explicit MotionWork(ompl::base::StateSpacePtr stateSpace)
            : space(std::move(stateSpace)), state(space->allocState())
        {
        }
        ~MotionWork() { space->freeState(state); }
        MotionWork(const MotionWork&) = delete;
        MotionWork& operator=(const MotionWork&) = delete;

        ompl::base::StateSpacePtr space;
        ompl::base::State* state;                     ///< the interpolated state being checked
        std::vector<double> from, to;                 ///< full positions of the motion's ends
        std::vector<double> steps;                    ///< per group variable: how far the motion moves it
        std::vector<double> worldMotion, selfMotion;  ///< per entry: most it moves over the whole motion
        std::vector<std::uint8_t> worldActive, selfActive;
        std::vector<std::uint8_t> allActive;  ///< all ones (full checks of the ends)
        std::vector<double> worldTarget, selfTarget;
        std::vector<double> records;  ///< per evaluated state: world, then self clearances
        std::vector<double>
            reached;  ///< per evaluated state and entry: the target its clearance was refined to
        std::vector<double> recordT;  ///< per evaluated state: its fraction of the motion
        std::vector<int> short_;      ///< entries a segment's first clearances do not certify
        std::vector<double> shortNeed;  ///< their local bounds (RobotMotionValidator::Run::localNeed)
        /// Per motion term (CoverChecker::motionTerms): how far the later joints of its path move its tree
        /// over the whole motion.
        std::vector<double> suffix;
        /// Per evaluated state: its link poses; per motion term about an axis, its tree's greatest distance
        /// from the axis, and per tree whether those are computed.
        std::vector<Eigen::Isometry3d> recordPoses;
        std::vector<double> levers;
        std::vector<std::uint8_t> leversDone;
        /// The last two motion ends checked in full on this scratch set, as evaluated (before refinement): a
        /// motion from where the last one ended, or from the same state again, starts from them.
        struct End
        {
            bool used{false};
            bool fcl{false};  ///< evaluated with FCL deciding what the covers left open
            bool valid{false};
            std::vector<double> positions;  ///< full
            std::vector<double> record;
            std::vector<Eigen::Isometry3d> poses;
        };
        End ends[2];
        int nextEnd{0};
        std::vector<Interval> queue;
        std::size_t head{0};
    };

    struct RobotValidityChecker::Scratch
    {
        std::vector<double> positions;
        std::vector<Eigen::Isometry3d> linkPoses;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> bodies;  ///< one per RobotBody
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> grown;   ///< per world part with its own shape
        /// Per world part: the object checked against the world (its own, else the body's).
        std::vector<fcl::CollisionObjectd*> parts;
        std::vector<std::uint64_t> placed;  ///< per body: placeStamp when placed in this check
        std::uint64_t placeStamp{0};
        fcl::CollisionRequestd collisionRequest;
        fcl::CollisionResultd collisionResult;
        fcl::DistanceRequestd distanceRequest;
        fcl::DistanceResultd distanceResult;
        CoverChecker::Work work;
        bool workReady{false};
        std::unique_ptr<MotionWork> motion;  ///< made by the first motion check on this scratch set
        CounterSet counters;
    };
}  // namespace ompl_mgs
