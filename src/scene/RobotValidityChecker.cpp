#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/FastKinematics.h>
#include <ompl_mgs/scene/RobotValidityChecker.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "AxisDistance.h"
#include "BoxDistance.h"
#include "CheckerScratch.h"
#include "PaddedGeometry.h"

namespace ompl_mgs
{
    namespace
    {
        /// What the broadphase callbacks need; lives on the caller's stack.
        struct WorldQuery
        {
            const fcl::CollisionObjectd* robotObject;
            fcl::CollisionRequestd* request;
            fcl::CollisionResultd* result;
            fcl::DistanceRequestd* distanceRequest;
            fcl::DistanceResultd* distanceResult;
            const CollisionWorld* world;
            int hitBody{-1};
            double minDistance{std::numeric_limits<double>::infinity()};
        };

        /// fcl::AABB::overlap lives in FCL's shared library; inlined here it costs a few comparisons.
        inline bool boxesOverlap(const fcl::AABBd& a, const fcl::AABBd& b)
        {
            return a.min_[0] <= b.max_[0] && b.min_[0] <= a.max_[0] && a.min_[1] <= b.max_[1] &&
                   b.min_[1] <= a.max_[1] && a.min_[2] <= b.max_[2] && b.min_[2] <= a.max_[2];
        }

        bool collideCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data)
        {
            auto& query = *static_cast<WorldQuery*>(data);
            query.result->clear();
            fcl::collide(a, b, *query.request, *query.result);
            if (!query.result->isCollision())
                return false;
            const fcl::CollisionObjectd* worldObject = a == query.robotObject ? b : a;
            query.hitBody = query.world->bodyIndex(worldObject);
            return true;  // one contact is enough
        }

        /// FCL's distance of two placed objects. FCL 0.7's GJK distance (libccd) can stop early and overstate
        /// a distance, and the answer depends on the argument order (box-box pairs off by 0.1 m seen): the
        /// smaller of both orders. Two meshes need no GJK (exact triangle-triangle distances under a BVH
        /// traversal that prunes by lower bounds only): both orders agreed to 3e-16 m on 604 Panda link
        /// pairs, so one call does.
        double smallerOfBothOrders(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b,
                                   const fcl::DistanceRequestd& request, fcl::DistanceResultd& result)
        {
            const auto once = [&](const fcl::CollisionObjectd* first, const fcl::CollisionObjectd* second)
            {
                result.clear();
                try
                {
                    return fcl::distance(first, second, request, result);
                }
                catch (const std::exception&)
                {
                    // The signed distance (EPA) throws on some penetrating pairs (degenerate face); only
                    // penetrating pairs get there, so the distance is at most zero.
                    return 0.0;
                }
            };
            const double d = once(a, b);
            if (a->getObjectType() == fcl::OT_BVH && b->getObjectType() == fcl::OT_BVH)
                return d;
            return std::min(d, once(b, a));
        }

        bool distanceCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& bound)
        {
            auto& query = *static_cast<WorldQuery*>(data);
            const double d = smallerOfBothOrders(a, b, *query.distanceRequest, *query.distanceResult);
            if (d < query.minDistance)
                query.minDistance = d;
            bound = query.minDistance;  // lets the tree prune bodies farther than the best so far
            return query.minDistance <= 0.0;
        }
    }  // namespace

    // OMPL's two base constructors both keep only the raw pointer, so one can serve for both.
    RobotValidityChecker::RobotValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const RobotModel> model,
                                               const PlanningGroup& group,
                                               std::shared_ptr<const CollisionWorld> world,
                                               std::vector<double> fixedPositions, double padding,
                                               StateCheck check)
        : RobotValidityChecker(si.get(), std::move(model), group, std::move(world), std::move(fixedPositions),
                               padding, check)
    {
    }

    RobotValidityChecker::RobotValidityChecker(ompl::base::SpaceInformation* si,
                                               std::shared_ptr<const RobotModel> model,
                                               const PlanningGroup& group,
                                               std::shared_ptr<const CollisionWorld> world,
                                               std::vector<double> fixedPositions, double padding,
                                               StateCheck check)
        : ompl::base::StateValidityChecker(si),
          model_(std::move(model)),
          group_(group),
          world_(std::move(world)),
          mapping_(model_, group_, fixedPositions),
          check_(check),
          padding_(padding)
    {
        initialise(std::move(fixedPositions));
    }

    RobotValidityChecker::~RobotValidityChecker()
    {
        delete spare_.exchange(nullptr);
    }

    void RobotValidityChecker::initialise(std::vector<double> fixedPositions)
    {
        if (!model_ || !world_)
            throw std::invalid_argument("RobotValidityChecker: model and world are required");
        if (fixedPositions.size() != model_->variableCount())
            throw std::invalid_argument(
                "RobotValidityChecker: fixedPositions needs one value per robot variable");
        if (!(padding_ >= 0.0) || !std::isfinite(padding_))
        {
            std::ostringstream text;
            text << "must be a finite number of metres >= 0, got " << padding_;
            throw InputError("padding", text.str());
        }
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;

        for (const int v : group_.variables)
            if (model_->variableBounded(static_cast<std::size_t>(v)))
                boundedGroupVariables_.push_back(v);

        std::vector<int> firstBodyOfLink(model_->linkCount() + 1, 0);
        for (std::size_t link = 0; link < model_->linkCount(); ++link)
        {
            firstBodyOfLink[link] = static_cast<int>(robotBodies_.size());
            const auto& shapes = model_->collisionGeometry(link);
            for (std::size_t g = 0; g < shapes.size(); ++g)
                robotBodies_.push_back({static_cast<int>(link), static_cast<int>(g)});
        }
        firstBodyOfLink[model_->linkCount()] = static_cast<int>(robotBodies_.size());

        // Links that no group variable moves keep one pose for the whole query: their collisions (with the
        // world and with each other) are decided once here instead of in every check.
        std::vector<char> linkMoves(model_->linkCount(), 0);
        for (std::size_t link = 0; link < model_->linkCount(); ++link)
            linkMoves[link] = linkMovesWithGroup(static_cast<int>(link)) ? 1 : 0;
        bodyMoves_.assign(robotBodies_.size(), 0);
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
        {
            bodyMoves_[i] = linkMoves[static_cast<std::size_t>(robotBodies_[i].link)];
            (bodyMoves_[i] ? movingBodies_ : staticBodies_).push_back(static_cast<int>(i));
        }
        std::vector<std::pair<int, int>> staticPairs;
        for (const auto& [linkA, linkB] : model_->selfCollisionPairs())
            for (int a = firstBodyOfLink[linkA]; a < firstBodyOfLink[linkA + 1]; ++a)
                for (int b = firstBodyOfLink[linkB]; b < firstBodyOfLink[linkB + 1]; ++b)
                {
                    const bool fixed = !linkMoves[static_cast<std::size_t>(linkA)] &&
                                       !linkMoves[static_cast<std::size_t>(linkB)];
                    (fixed ? staticPairs : selfPairs_).emplace_back(a, b);
                }
        makeWorldParts();
        fast_ = std::make_unique<const FastKinematics>(*model_);
        pool_.reserve(16);
        allScratch_.reserve(16);

        std::unique_ptr<Scratch> scratch = acquire();
        placeRobot(*scratch);
        staticFinding_ = findCollision(*scratch, staticPairs, staticBodies_);
        release(std::move(scratch));
        if (check_ == StateCheck::Covers)
            covers();
    }

    void RobotValidityChecker::makeWorldParts()
    {
        partBegin_.assign(1, 0);
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
        {
            const RobotBody& body = robotBodies_[i];
            const LinkGeometry& shape = model_->collisionGeometry(
                static_cast<std::size_t>(body.link))[static_cast<std::size_t>(body.geometry)];
            if (padding_ == 0.0 || !bodyMoves_[i])
                worldParts_.push_back({nullptr, shape.origin});
            else if (auto grown = grownPrimitive(*shape.geometry, padding_))
                worldParts_.push_back({std::move(grown), shape.origin});
            else
            {
                // A mesh: its cover's coarse spheres, grown (the same geometry the cover checker tests).
                const BodyCover& cover = model_->cover(static_cast<std::size_t>(body.link),
                                                       static_cast<std::size_t>(body.geometry));
                for (const CoverSphere& s : paddedSpheres(cover, padding_))
                    worldParts_.push_back({std::make_shared<fcl::Sphered>(s.radius),
                                           shape.origin * Eigen::Translation3d(s.center)});
            }
            partBegin_.push_back(static_cast<int>(worldParts_.size()));
            bodyAxes_.push_back(axisShapeOf(*shape.geometry, shape.origin));
            bodyBoxes_.push_back(boxShapeOf(*shape.geometry, shape.origin));
            bodyHulls_.push_back(enclosingCapsuleOf(*shape.geometry, shape.origin));
        }
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
            for (int k = partBegin_[i]; k < partBegin_[i + 1]; ++k)
            {
                const WorldPart& part = worldParts_[static_cast<std::size_t>(k)];
                const LinkGeometry& shape = model_->collisionGeometry(static_cast<std::size_t>(
                    robotBodies_[i].link))[static_cast<std::size_t>(robotBodies_[i].geometry)];
                partAxes_.push_back(
                    axisShapeOf(part.geometry ? *part.geometry : *shape.geometry, part.offset));
                partBoxes_.push_back(
                    boxShapeOf(part.geometry ? *part.geometry : *shape.geometry, part.offset));
                partHulls_.push_back(
                    enclosingCapsuleOf(part.geometry ? *part.geometry : *shape.geometry, part.offset));
            }
        bool worldHasMeshes = false;
        for (std::size_t o = 0; o < world_->bodyCount(); ++o)
            worldHasMeshes = worldHasMeshes || world_->object(o).getObjectType() != fcl::OT_GEOM;
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
        {
            bool closed = true;
            for (int k = partBegin_[i]; k < partBegin_[i + 1]; ++k)
            {
                const AxisShape& axis = partAxes_[static_cast<std::size_t>(k)];
                closed = closed && axis.valid && (axis.halfLength == 0.0 || !worldHasMeshes);
            }
            closedFormWorld_.push_back(closed ? 1 : 0);
            const LinkGeometry& shape = model_->collisionGeometry(static_cast<std::size_t>(
                robotBodies_[i].link))[static_cast<std::size_t>(robotBodies_[i].geometry)];
            meshBody_.push_back(shape.geometry->getObjectType() == fcl::OT_BVH ? 1 : 0);
        }
        worldHasMeshes_ = worldHasMeshes;
    }

    const CoverChecker& RobotValidityChecker::covers() const
    {
        std::call_once(
            coversOnce_,
            [this]()
            {
                std::vector<CoverChecker::Body> bodies;
                for (std::size_t i = 0; i < robotBodies_.size(); ++i)
                    bodies.push_back({robotBodies_[i].link, robotBodies_[i].geometry, bodyMoves_[i] != 0});
                covers_ = std::make_unique<const CoverChecker>(*model_, bodies, selfPairs_, padding_, world_,
                                                               group_.variables);
            });
        return *covers_;
    }

    bool RobotValidityChecker::linkMovesWithGroup(int link) const
    {
        const auto inGroup = [this](const Joint& joint)
        {
            for (int k = 0; k < joint.variableCount; ++k)
                if (std::find(group_.variables.begin(), group_.variables.end(), joint.firstVariable + k) !=
                    group_.variables.end())
                    return true;
            return false;
        };
        for (int j = model_->parentJointOfLink(static_cast<std::size_t>(link)); j >= 0;)
        {
            const Joint& joint = model_->joint(static_cast<std::size_t>(j));
            if (inGroup(joint) ||
                (joint.mimicJoint >= 0 && inGroup(model_->joint(static_cast<std::size_t>(joint.mimicJoint)))))
                return true;
            j = model_->parentJointOfLink(static_cast<std::size_t>(joint.parentLink));
        }
        return false;
    }

    std::unique_ptr<RobotValidityChecker::Scratch> RobotValidityChecker::acquire() const
    {
        if (Scratch* spare = spare_.exchange(nullptr, std::memory_order_acquire))
            return std::unique_ptr<Scratch>(spare);
        {
            std::lock_guard<std::mutex> lock(poolMutex_);
            if (!pool_.empty())
            {
                std::unique_ptr<Scratch> scratch = std::move(pool_.back());
                pool_.pop_back();
                return scratch;
            }
        }
        // First use by one more concurrent thread: build a scratch set (the only allocation).
        auto scratch = std::make_unique<Scratch>();
        scratch->positions.assign(mapping_.fixedPositions().begin(), mapping_.fixedPositions().end());
        scratch->linkPoses.assign(model_->linkCount(), Eigen::Isometry3d::Identity());
        scratch->bodies.reserve(robotBodies_.size());
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
        {
            const LinkGeometry& shape = model_->collisionGeometry(
                static_cast<std::size_t>(robotBodies_[i].link))[robotBodies_[i].geometry];
            auto object = std::make_unique<fcl::CollisionObjectd>(shape.geometry);
            object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
            scratch->bodies.push_back(std::move(object));
        }
        scratch->grown.resize(worldParts_.size());
        scratch->parts.resize(worldParts_.size());
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
            for (int k = partBegin_[i]; k < partBegin_[i + 1]; ++k)
            {
                const WorldPart& part = worldParts_[static_cast<std::size_t>(k)];
                if (!part.geometry)
                {
                    scratch->parts[static_cast<std::size_t>(k)] = scratch->bodies[i].get();
                    continue;
                }
                auto& object = scratch->grown[static_cast<std::size_t>(k)];
                object = std::make_unique<fcl::CollisionObjectd>(part.geometry);
                object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
                scratch->parts[static_cast<std::size_t>(k)] = object.get();
            }
        scratch->placed.assign(robotBodies_.size(), 0);
        scratch->collisionRequest.num_max_contacts = 1;
        scratch->collisionRequest.enable_contact = false;
        scratch->distanceRequest.enable_nearest_points = false;
        scratch->distanceRequest.enable_signed_distance = true;
        std::lock_guard<std::mutex> lock(poolMutex_);
        allScratch_.push_back(scratch.get());
        return scratch;
    }

    void RobotValidityChecker::release(std::unique_ptr<Scratch> scratch) const
    {
        Scratch* expected = nullptr;
        if (spare_.compare_exchange_strong(expected, scratch.get(), std::memory_order_release,
                                           std::memory_order_relaxed))
        {
            scratch.release();  // owned by spare_ now
            return;
        }
        std::lock_guard<std::mutex> lock(poolMutex_);
        pool_.push_back(std::move(scratch));
    }

    void RobotValidityChecker::placeBody(Scratch& scratch, int body) const
    {
        const auto i = static_cast<std::size_t>(body);
        if (scratch.placed[i] == scratch.placeStamp)
            return;
        scratch.placed[i] = scratch.placeStamp;
        const RobotBody& b = robotBodies_[i];
        const Eigen::Isometry3d& linkPose = scratch.linkPoses[static_cast<std::size_t>(b.link)];
        const LinkGeometry& shape = model_->collisionGeometry(static_cast<std::size_t>(b.link))[b.geometry];
        fcl::CollisionObjectd& object = *scratch.bodies[i];
        object.setTransform(linkPose * shape.origin);
        object.computeAABB();
        for (int k = partBegin_[i]; k < partBegin_[i + 1]; ++k)
            if (fcl::CollisionObjectd* grown = scratch.grown[static_cast<std::size_t>(k)].get())
            {
                grown->setTransform(linkPose * worldParts_[static_cast<std::size_t>(k)].offset);
                grown->computeAABB();
            }
    }

    void RobotValidityChecker::placeRobot(Scratch& scratch) const
    {
        model_->forwardKinematics(scratch.positions.data(), scratch.linkPoses.data());
        ++scratch.placeStamp;
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
            placeBody(scratch, static_cast<int>(i));
    }

    RobotValidityChecker::Finding RobotValidityChecker::checkLimits(const double* q) const
    {
        Finding finding;
        for (const int v : boundedGroupVariables_)
        {
            const auto i = static_cast<std::size_t>(v);
            if (!(q[i] >= model_->variableLower(i) && q[i] <= model_->variableUpper(i)))
            {
                finding.kind = Finding::Kind::JointLimit;
                finding.first = v;
                return finding;
            }
        }
        return finding;
    }

    RobotValidityChecker::Finding RobotValidityChecker::evaluate(Scratch& scratch) const
    {
        return check_ == StateCheck::Covers ? evaluateCovers(scratch) : evaluateFcl(scratch);
    }

    RobotValidityChecker::Finding RobotValidityChecker::evaluateFcl(Scratch& scratch) const
    {
        Finding finding = checkLimits(scratch.positions.data());
        if (finding.kind != Finding::Kind::None)
            return finding;
        if (staticFinding_.kind != Finding::Kind::None)
            return staticFinding_;
        placeRobot(scratch);
        return findCollision(scratch, selfPairs_, movingBodies_);
    }

    RobotValidityChecker::Finding RobotValidityChecker::evaluateCovers(Scratch& scratch) const
    {
        Finding finding = checkLimits(scratch.positions.data());
        if (finding.kind != Finding::Kind::None)
            return finding;
        if (staticFinding_.kind != Finding::Kind::None)
            return staticFinding_;
        const CoverChecker& checker = covers();
        if (!scratch.workReady)
        {
            checker.prepare(scratch.work);
            scratch.workReady = true;
        }
        fast_->compute(scratch.positions.data(), scratch.linkPoses.data());
        if (!checker.decide(scratch.work, scratch.linkPoses.data(), CoverChecker::Query()))
        {
            scratch.counters.add(Counter::CoverContact);
            finding.kind =
                Finding::Kind::WorldCollision;  // which pair is not recorded (explainInvalid asks FCL)
            return finding;
        }
        if (scratch.work.worldUndecided.empty() && scratch.work.selfUndecided.empty())
        {
            scratch.counters.add(Counter::CoverFree);
            return finding;
        }
        return undecidedPairs(scratch);
    }

    RobotValidityChecker::Finding RobotValidityChecker::undecidedPairs(Scratch& scratch) const
    {
        // The same tests as evaluateFcl's (bounding boxes, then the narrow phase, on the model's own poses)
        // on the open pairs only.
        scratch.counters.add(Counter::ByFcl);
        model_->forwardKinematics(scratch.positions.data(), scratch.linkPoses.data());
        ++scratch.placeStamp;
        const CoverChecker& checker = covers();
        Finding finding;
        for (const int p : scratch.work.selfUndecided)
        {
            const auto [a, b] = checker.selfPair(static_cast<std::size_t>(p));
            placeBody(scratch, a);
            placeBody(scratch, b);
            scratch.counters.add(Counter::FclPairs);
            if (selfPairCollides(scratch, a, b))
                return {Finding::Kind::SelfCollision, a, b};
        }
        for (const auto& [body, obstacle] : scratch.work.worldUndecided)
        {
            placeBody(scratch, body);
            const fcl::CollisionObjectd& worldObject = world_->object(static_cast<std::size_t>(obstacle));
            for (int k = partBegin_[static_cast<std::size_t>(body)];
                 k < partBegin_[static_cast<std::size_t>(body) + 1]; ++k)
            {
                fcl::CollisionObjectd* part = scratch.parts[static_cast<std::size_t>(k)];
                scratch.counters.add(Counter::FclPairs);
                if (!boxesOverlap(part->getAABB(), worldObject.getAABB()))
                    continue;
                scratch.collisionResult.clear();
                // The broadphase hands FCL (world object, robot object): the same order, the same answer.
                fcl::collide(&worldObject, part, scratch.collisionRequest, scratch.collisionResult);
                if (scratch.collisionResult.isCollision())
                {
                    finding.kind = Finding::Kind::WorldCollision;
                    finding.first = body;
                    finding.second = obstacle;
                    return finding;
                }
            }
        }
        return finding;
    }

    bool RobotValidityChecker::selfPairCollides(Scratch& scratch, int a, int b) const
    {
        fcl::CollisionObjectd& objectA = *scratch.bodies[static_cast<std::size_t>(a)];
        fcl::CollisionObjectd& objectB = *scratch.bodies[static_cast<std::size_t>(b)];
        // FCL's narrow phase does not test bounding boxes first; this rejects most pairs cheaply.
        if (!boxesOverlap(objectA.getAABB(), objectB.getAABB()))
            return false;
        scratch.collisionResult.clear();
        fcl::collide(&objectA, &objectB, scratch.collisionRequest, scratch.collisionResult);
        return scratch.collisionResult.isCollision();
    }

    RobotValidityChecker::Finding RobotValidityChecker::findCollision(
        Scratch& scratch, const std::vector<std::pair<int, int>>& pairs,
        const std::vector<int>& worldBodies) const
    {
        Finding finding;
        for (const auto& [a, b] : pairs)
            if (selfPairCollides(scratch, a, b))
                return {Finding::Kind::SelfCollision, a, b};

        if (world_->bodyCount() == 0)
            return finding;
        for (const int i : worldBodies)
            for (int k = partBegin_[static_cast<std::size_t>(i)];
                 k < partBegin_[static_cast<std::size_t>(i) + 1]; ++k)
            {
                fcl::CollisionObjectd* part = scratch.parts[static_cast<std::size_t>(k)];
                WorldQuery query{part,
                                 &scratch.collisionRequest,
                                 &scratch.collisionResult,
                                 &scratch.distanceRequest,
                                 &scratch.distanceResult,
                                 world_.get()};
                world_->manager().collide(part, &query, collideCallback);
                if (query.hitBody >= 0)
                {
                    finding.kind = Finding::Kind::WorldCollision;
                    finding.first = i;
                    finding.second = query.hitBody;
                    return finding;
                }
            }
        return finding;
    }

    std::string RobotValidityChecker::describe(const Finding& finding) const
    {
        const auto linkOf = [this](int body) -> const std::string&
        {
            return model_->linkName(
                static_cast<std::size_t>(robotBodies_[static_cast<std::size_t>(body)].link));
        };
        switch (finding.kind)
        {
            case Finding::Kind::None:
                return "";
            case Finding::Kind::JointLimit:
                return "joint " + model_->variableNames()[static_cast<std::size_t>(finding.first)] +
                       " out of limits";
            case Finding::Kind::SelfCollision:
                return linkOf(finding.first) + " <-> " + linkOf(finding.second);
            case Finding::Kind::WorldCollision:
                return linkOf(finding.first) + " <-> " +
                       world_->body(static_cast<std::size_t>(finding.second)).objectId;
        }
        return "";
    }

    void RobotValidityChecker::count(Scratch& scratch, const Finding& finding) const
    {
        scratch.counters.add(Counter::States);
        if (finding.kind != Finding::Kind::None)
            scratch.counters.add(Counter::InvalidStates);
        if (finding.kind == Finding::Kind::JointLimit)
            scratch.counters.add(Counter::ByLimits);
        else if (staticFinding_.kind != Finding::Kind::None)
            scratch.counters.add(Counter::ByStatic);
        else if (check_ == StateCheck::Fcl)
            scratch.counters.add(Counter::ByFcl);
    }

    bool RobotValidityChecker::isValid(const ompl::base::State* state) const
    {
        std::unique_ptr<Scratch> scratch = acquire();
        mapping_.toFull(*si_->getStateSpace(), state, scratch->positions.data());
        const Finding finding = evaluate(*scratch);
        count(*scratch, finding);
        release(std::move(scratch));
        return finding.kind == Finding::Kind::None;
    }

    bool RobotValidityChecker::isValidFull(const double* positions) const
    {
        std::unique_ptr<Scratch> scratch = acquire();
        std::copy(positions, positions + model_->variableCount(), scratch->positions.begin());
        const Finding finding = evaluate(*scratch);
        count(*scratch, finding);
        release(std::move(scratch));
        return finding.kind == Finding::Kind::None;
    }

    std::optional<std::string> RobotValidityChecker::explainInvalidFull(const double* positions) const
    {
        std::unique_ptr<Scratch> scratch = acquire();
        std::copy(positions, positions + model_->variableCount(), scratch->positions.begin());
        const Finding finding = evaluateFcl(*scratch);
        release(std::move(scratch));
        if (finding.kind == Finding::Kind::None)
            return std::nullopt;
        return describe(finding);
    }

    std::optional<std::string> RobotValidityChecker::explainInvalid(const ompl::base::State* state) const
    {
        std::vector<double> positions(model_->variableCount());
        mapping_.toFull(*si_->getStateSpace(), state, positions.data());
        return explainInvalidFull(positions.data());
    }

    double RobotValidityChecker::exactWorldClearance(Scratch& scratch, int body, double below) const
    {
        if (world_->bodyCount() == 0)
            return std::numeric_limits<double>::infinity();
        scratch.counters.add(Counter::ExactClearances);
        const auto b = static_cast<std::size_t>(body);
        const WorldDistanceGrid& grid = covers().grid();
        double best = std::numeric_limits<double>::infinity();
        // Spheres and capsules in closed form (at scratch.linkPoses, the record's poses), the others with
        // FCL (at the model's poses, placed once). Obstacle by obstacle, not through the broadphase
        // manager, whose distance traversal allocates. Each obstacle is measured exactly only below
        // cap(): a bound at or above it cannot become the smallest below `below`.
        const auto cap = [&]
        {
            return std::min(best, below);
        };
        bool placed = false;
        const Eigen::Isometry3d& linkPose = scratch.linkPoses[static_cast<std::size_t>(robotBodies_[b].link)];
        for (int k = partBegin_[b]; k < partBegin_[b + 1] && best > 0.0; ++k)
        {
            // The part placed once: its sphere or capsule (else a cylinder's capsule, a lower bound) with
            // its bounding box, or its box.
            const AxisShape& axis = partAxes_[static_cast<std::size_t>(k)];
            const AxisShape& hull = partHulls_[static_cast<std::size_t>(k)];
            const AxisShape& round = axis.valid ? axis : hull;
            Eigen::Vector3d a = Eigen::Vector3d::Zero(), e = Eigen::Vector3d::Zero();
            if (round.valid)
                round.ends(linkPose, a, e);
            const Eigen::Vector3d lower = a.cwiseMin(e).array() - round.radius;
            const Eigen::Vector3d upper = a.cwiseMax(e).array() + round.radius;
            const BoxShape& boxShape = partBoxes_[static_cast<std::size_t>(k)];
            const OrientedBox box = boxShape.valid ? boxShape.placed(linkPose) : OrientedBox{};
            for (std::size_t o = 0; o < world_->bodyCount() && best > 0.0; ++o)
            {
                const ObstacleShape& obstacle = grid.obstacle(o);
                if (axis.valid && axisDistanceApplies(obstacle, axis.halfLength == 0.0))
                {
                    const double gap = obstacle.boundingBoxGap(lower, upper);
                    best = std::min(best, gap < cap()
                                              ? segmentObstacleDistance(obstacle, a, e, axis.radius, cap())
                                              : gap);
                    continue;
                }
                if (boxShape.valid)
                    if (const std::optional<double> d = boxObstacleDistance(box, obstacle, cap()))
                    {
                        best = std::min(best, *d);
                        continue;
                    }
                if (hull.valid && axisDistanceApplies(obstacle, false))
                {
                    // A cylinder: its capsule's distance first, enough when it reaches what is asked.
                    const double bound = segmentObstacleDistance(obstacle, a, e, hull.radius, cap());
                    if (bound >= cap())
                    {
                        best = std::min(best, bound);
                        continue;
                    }
                }
                if (!placed)
                {
                    model_->forwardKinematics(scratch.positions.data(), scratch.linkPoses.data());
                    ++scratch.placeStamp;
                    placeBody(scratch, body);
                    placed = true;
                }
                fcl::CollisionObjectd* part = scratch.parts[static_cast<std::size_t>(k)];
                const fcl::CollisionObjectd& worldObject = world_->object(o);
                const double gap = part->getAABB().distance(worldObject.getAABB());
                if (gap >= cap())
                {
                    best = std::min(best, gap);
                    continue;
                }
                best = std::min(best, smallerOfBothOrders(part, &worldObject, scratch.distanceRequest,
                                                          scratch.distanceResult));
            }
        }
        return best;
    }

    bool RobotValidityChecker::closedFormSelfDistance(int a, int b) const
    {
        // Spheres and capsules against each other or against a box; two boxes go to FCL.
        const auto axis = [&](int i)
        {
            return bodyAxes_[static_cast<std::size_t>(i)].valid;
        };
        const auto box = [&](int i)
        {
            return bodyBoxes_[static_cast<std::size_t>(i)].valid;
        };
        return (axis(a) && (axis(b) || box(b))) || (box(a) && axis(b));
    }

    std::optional<double> RobotValidityChecker::roundSelfDistance(const Scratch& scratch, int a, int b,
                                                                  double below) const
    {
        // Each body's sphere or capsule, else the capsule around its cylinder.
        const auto round = [&](int i) -> const AxisShape*
        {
            const auto k = static_cast<std::size_t>(i);
            return bodyAxes_[k].valid ? &bodyAxes_[k] : bodyHulls_[k].valid ? &bodyHulls_[k] : nullptr;
        };
        const auto pose = [&](int i) -> const Eigen::Isometry3d&
        {
            return scratch
                .linkPoses[static_cast<std::size_t>(robotBodies_[static_cast<std::size_t>(i)].link)];
        };
        const AxisShape* ra = round(a);
        const AxisShape* rb = round(b);
        Eigen::Vector3d a0, a1;
        if (ra && rb)
        {
            Eigen::Vector3d b0, b1;
            ra->ends(pose(a), a0, a1);
            rb->ends(pose(b), b0, b1);
            // Segment distances are exact up to rounding; 1e-9 m keeps the result a lower bound.
            return segmentSegmentDistance(a0, a1, b0, b1) - ra->radius - rb->radius - 1e-9;
        }
        const int rounded = ra ? a : b, boxed = ra ? b : a;
        const AxisShape* r = ra ? ra : rb;
        if (!r || !bodyBoxes_[static_cast<std::size_t>(boxed)].valid)
            return std::nullopt;
        r->ends(pose(rounded), a0, a1);
        return segmentBoxDistance(bodyBoxes_[static_cast<std::size_t>(boxed)].placed(pose(boxed)), a0, a1,
                                  r->radius, below);
    }

    double RobotValidityChecker::exactSelfDistance(Scratch& scratch, int a, int b, double below) const
    {
        scratch.counters.add(Counter::ExactClearances);
        // Closed form where both shapes allow it; with a cylinder its capsule's distance is a lower bound,
        // enough when it reaches `below`; FCL for the rest.
        const bool closed = closedFormSelfDistance(a, b);
        if (closed || below < std::numeric_limits<double>::infinity())
            if (const std::optional<double> d = roundSelfDistance(scratch, a, b, below))
                if (closed || *d >= below)
                    return *d;
        model_->forwardKinematics(scratch.positions.data(), scratch.linkPoses.data());
        ++scratch.placeStamp;
        placeBody(scratch, a);
        placeBody(scratch, b);
        return smallerOfBothOrders(scratch.bodies[static_cast<std::size_t>(a)].get(),
                                   scratch.bodies[static_cast<std::size_t>(b)].get(), scratch.distanceRequest,
                                   scratch.distanceResult);
    }

    double RobotValidityChecker::worldDistance(Scratch& scratch) const
    {
        placeRobot(scratch);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < scratch.parts.size() && best > 0.0; ++i)
        {
            WorldQuery query{scratch.parts[i],         &scratch.collisionRequest, &scratch.collisionResult,
                             &scratch.distanceRequest, &scratch.distanceResult,   world_.get()};
            query.minDistance = best;
            world_->manager().distance(scratch.parts[i], &query, distanceCallback);
            best = std::min(best, query.minDistance);
        }
        return best;
    }

    double RobotValidityChecker::clearanceFull(const double* positions) const
    {
        if (world_->bodyCount() == 0)
            return std::numeric_limits<double>::infinity();
        std::unique_ptr<Scratch> scratch = acquire();
        std::copy(positions, positions + model_->variableCount(), scratch->positions.begin());
        const double distance = worldDistance(*scratch);
        release(std::move(scratch));
        return distance;
    }

    double RobotValidityChecker::clearance(const ompl::base::State* state) const
    {
        if (world_->bodyCount() == 0)
            return std::numeric_limits<double>::infinity();
        std::unique_ptr<Scratch> scratch = acquire();
        mapping_.toFull(*si_->getStateSpace(), state, scratch->positions.data());
        const double distance = worldDistance(*scratch);
        release(std::move(scratch));
        return distance;
    }

    CheckerCounters RobotValidityChecker::counters() const
    {
        CheckerCounters total;
        std::lock_guard<std::mutex> lock(poolMutex_);
        for (const Scratch* scratch : allScratch_)
            scratch->counters.addTo(total);
        return total;
    }

    void RobotValidityChecker::resetCounters()
    {
        std::lock_guard<std::mutex> lock(poolMutex_);
        for (Scratch* scratch : allScratch_)
            scratch->counters.reset();
    }
}  // namespace ompl_mgs
