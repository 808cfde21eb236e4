#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/scene/RobotValidityChecker.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace ompl_mgs
{
    /// Per-thread working memory of one check; sized once, reused for every check.
    struct RobotValidityChecker::Scratch
    {
        std::vector<double> positions;
        std::vector<Eigen::Isometry3d> linkPoses;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> bodies;  ///< one per RobotBody
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> padded;  ///< per RobotBody, null when not padded
        /// Per RobotBody: the object checked against the world (the padded one, else the real one).
        std::vector<fcl::CollisionObjectd*> worldSide;
        fcl::CollisionRequestd collisionRequest;
        fcl::CollisionResultd collisionResult;
        fcl::DistanceRequestd distanceRequest;
        fcl::DistanceResultd distanceResult;
    };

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

        /// The shape grown by p in every direction (contains every point within p of the shape), or null
        /// when the shape is not a primitive we can grow exactly.
        std::shared_ptr<fcl::CollisionGeometryd> grownShape(const fcl::CollisionGeometryd& shape, double p)
        {
            switch (shape.getNodeType())
            {
                case fcl::GEOM_BOX:
                {
                    const auto& box = static_cast<const fcl::Boxd&>(shape);
                    return std::make_shared<fcl::Boxd>(box.side + fcl::Vector3d::Constant(2.0 * p));
                }
                case fcl::GEOM_SPHERE:
                    return std::make_shared<fcl::Sphered>(static_cast<const fcl::Sphered&>(shape).radius + p);
                case fcl::GEOM_CAPSULE:
                {
                    // The round caps grow with the radius; the length of the straight part stays.
                    const auto& capsule = static_cast<const fcl::Capsuled&>(shape);
                    return std::make_shared<fcl::Capsuled>(capsule.radius + p, capsule.lz);
                }
                case fcl::GEOM_CYLINDER:
                {
                    const auto& cylinder = static_cast<const fcl::Cylinderd&>(shape);
                    return std::make_shared<fcl::Cylinderd>(cylinder.radius + p, cylinder.lz + 2.0 * p);
                }
                default:
                    return nullptr;
            }
        }

        bool distanceCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& bound)
        {
            auto& query = *static_cast<WorldQuery*>(data);
            // FCL 0.7's GJK distance (libccd) can stop early and overstate a distance, and the answer depends
            // on the argument order (box-box pairs off by 0.1 m seen); the smaller of both orders is kept.
            double d = std::numeric_limits<double>::infinity();
            for (const auto& [first, second] : {std::make_pair(a, b), std::make_pair(b, a)})
            {
                query.distanceResult->clear();
                try
                {
                    d = std::min(d,
                                 fcl::distance(first, second, *query.distanceRequest, *query.distanceResult));
                }
                catch (const std::exception&)
                {
                    // The signed distance (EPA) throws on some penetrating pairs (degenerate face); only
                    // penetrating pairs get there, so the distance is at most zero.
                    d = std::min(d, 0.0);
                }
            }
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
                                               std::vector<double> fixedPositions, double padding)
        : RobotValidityChecker(si.get(), std::move(model), group, std::move(world), std::move(fixedPositions),
                               padding)
    {
    }

    RobotValidityChecker::RobotValidityChecker(ompl::base::SpaceInformation* si,
                                               std::shared_ptr<const RobotModel> model,
                                               const PlanningGroup& group,
                                               std::shared_ptr<const CollisionWorld> world,
                                               std::vector<double> fixedPositions, double padding)
        : ompl::base::StateValidityChecker(si),
          model_(std::move(model)),
          group_(group),
          world_(std::move(world)),
          mapping_(model_, group_, fixedPositions),
          padding_(padding)
    {
        initialise(std::move(fixedPositions));
    }

    RobotValidityChecker::~RobotValidityChecker() = default;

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
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
            if (linkMoves[static_cast<std::size_t>(robotBodies_[i].link)])
                movingBodies_.push_back(static_cast<int>(i));
            else
                staticBodies_.push_back(static_cast<int>(i));
        std::vector<std::pair<int, int>> staticPairs;
        for (const auto& [linkA, linkB] : model_->selfCollisionPairs())
            for (int a = firstBodyOfLink[linkA]; a < firstBodyOfLink[linkA + 1]; ++a)
                for (int b = firstBodyOfLink[linkB]; b < firstBodyOfLink[linkB + 1]; ++b)
                {
                    const bool fixed = !linkMoves[static_cast<std::size_t>(linkA)] &&
                                       !linkMoves[static_cast<std::size_t>(linkB)];
                    (fixed ? staticPairs : selfPairs_).emplace_back(a, b);
                }
        makePaddedGeometry();
        pool_.reserve(16);

        std::unique_ptr<Scratch> scratch = acquire();
        placeRobot(*scratch);
        staticFinding_ = findCollision(*scratch, staticPairs, staticBodies_);
        release(std::move(scratch));
    }

    void RobotValidityChecker::makePaddedGeometry()
    {
        paddedGeometry_.assign(robotBodies_.size(), nullptr);
        if (padding_ == 0.0)
            return;
        for (const int i : movingBodies_)
        {
            const RobotBody& body = robotBodies_[static_cast<std::size_t>(i)];
            const LinkGeometry& shape =
                model_->collisionGeometry(static_cast<std::size_t>(body.link))[body.geometry];
            paddedGeometry_[static_cast<std::size_t>(i)] = grownShape(*shape.geometry, padding_);
            if (!paddedGeometry_[static_cast<std::size_t>(i)])
                throw InputError("padding",
                                 "link " + model_->linkName(static_cast<std::size_t>(body.link)) +
                                     " moves with group '" + group_.name + "' and has " + shape.description +
                                     " collision geometry; padding supports primitive link geometry "
                                     "(box, sphere, cylinder, capsule) only");
        }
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
        scratch->padded.resize(robotBodies_.size());
        scratch->worldSide.resize(robotBodies_.size());
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
        {
            const LinkGeometry& shape = model_->collisionGeometry(
                static_cast<std::size_t>(robotBodies_[i].link))[robotBodies_[i].geometry];
            auto object = std::make_unique<fcl::CollisionObjectd>(shape.geometry);
            object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
            scratch->worldSide[i] = object.get();
            scratch->bodies.push_back(std::move(object));
            if (paddedGeometry_[i])
            {
                scratch->padded[i] = std::make_unique<fcl::CollisionObjectd>(paddedGeometry_[i]);
                scratch->padded[i]->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
                scratch->worldSide[i] = scratch->padded[i].get();
            }
        }
        scratch->collisionRequest.num_max_contacts = 1;
        scratch->collisionRequest.enable_contact = false;
        scratch->distanceRequest.enable_nearest_points = false;
        scratch->distanceRequest.enable_signed_distance = true;
        return scratch;
    }

    void RobotValidityChecker::release(std::unique_ptr<Scratch> scratch) const
    {
        std::lock_guard<std::mutex> lock(poolMutex_);
        pool_.push_back(std::move(scratch));
    }

    void RobotValidityChecker::placeRobot(Scratch& scratch) const
    {
        model_->forwardKinematics(scratch.positions.data(), scratch.linkPoses.data());
        for (std::size_t i = 0; i < robotBodies_.size(); ++i)
        {
            const RobotBody& body = robotBodies_[i];
            const LinkGeometry& shape =
                model_->collisionGeometry(static_cast<std::size_t>(body.link))[body.geometry];
            fcl::CollisionObjectd& object = *scratch.bodies[i];
            object.setTransform(scratch.linkPoses[static_cast<std::size_t>(body.link)] * shape.origin);
            object.computeAABB();
            if (fcl::CollisionObjectd* padded = scratch.padded[i].get())
            {
                padded->setTransform(object.getTransform());
                padded->computeAABB();
            }
        }
    }

    RobotValidityChecker::Finding RobotValidityChecker::evaluate(Scratch& scratch) const
    {
        Finding finding;
        const double* q = scratch.positions.data();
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

        if (staticFinding_.kind != Finding::Kind::None)
            return staticFinding_;
        placeRobot(scratch);
        return findCollision(scratch, selfPairs_, movingBodies_);
    }

    RobotValidityChecker::Finding RobotValidityChecker::findCollision(
        Scratch& scratch, const std::vector<std::pair<int, int>>& pairs,
        const std::vector<int>& worldBodies) const
    {
        Finding finding;
        for (const auto& [a, b] : pairs)
        {
            fcl::CollisionObjectd& objectA = *scratch.bodies[static_cast<std::size_t>(a)];
            fcl::CollisionObjectd& objectB = *scratch.bodies[static_cast<std::size_t>(b)];
            // FCL's narrow phase does not test bounding boxes first; this rejects most pairs cheaply.
            if (!boxesOverlap(objectA.getAABB(), objectB.getAABB()))
                continue;
            scratch.collisionResult.clear();
            fcl::collide(&objectA, &objectB, scratch.collisionRequest, scratch.collisionResult);
            if (scratch.collisionResult.isCollision())
            {
                finding.kind = Finding::Kind::SelfCollision;
                finding.first = a;
                finding.second = b;
                return finding;
            }
        }

        if (world_->bodyCount() == 0)
            return finding;
        for (const int i : worldBodies)
        {
            fcl::CollisionObjectd* body = scratch.worldSide[static_cast<std::size_t>(i)];
            WorldQuery query{body,
                             &scratch.collisionRequest,
                             &scratch.collisionResult,
                             &scratch.distanceRequest,
                             &scratch.distanceResult,
                             world_.get()};
            world_->manager().collide(body, &query, collideCallback);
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

    bool RobotValidityChecker::isValid(const ompl::base::State* state) const
    {
        std::unique_ptr<Scratch> scratch = acquire();
        mapping_.toFull(*si_->getStateSpace(), state, scratch->positions.data());
        const bool valid = evaluate(*scratch).kind == Finding::Kind::None;
        release(std::move(scratch));
        checks_.fetch_add(1, std::memory_order_relaxed);
        if (!valid)
            invalid_.fetch_add(1, std::memory_order_relaxed);
        return valid;
    }

    bool RobotValidityChecker::isValidFull(const double* positions) const
    {
        std::unique_ptr<Scratch> scratch = acquire();
        std::copy(positions, positions + model_->variableCount(), scratch->positions.begin());
        const bool valid = evaluate(*scratch).kind == Finding::Kind::None;
        release(std::move(scratch));
        checks_.fetch_add(1, std::memory_order_relaxed);
        if (!valid)
            invalid_.fetch_add(1, std::memory_order_relaxed);
        return valid;
    }

    std::optional<std::string> RobotValidityChecker::explainInvalidFull(const double* positions) const
    {
        std::unique_ptr<Scratch> scratch = acquire();
        std::copy(positions, positions + model_->variableCount(), scratch->positions.begin());
        const Finding finding = evaluate(*scratch);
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

    double RobotValidityChecker::worldDistance(Scratch& scratch) const
    {
        placeRobot(scratch);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < scratch.worldSide.size() && best > 0.0; ++i)
        {
            WorldQuery query{scratch.worldSide[i],     &scratch.collisionRequest, &scratch.collisionResult,
                             &scratch.distanceRequest, &scratch.distanceResult,   world_.get()};
            query.minDistance = best;
            world_->manager().distance(scratch.worldSide[i], &query, distanceCallback);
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

    void RobotValidityChecker::resetCounters()
    {
        checks_.store(0, std::memory_order_relaxed);
        invalid_.store(0, std::memory_order_relaxed);
    }
}  // namespace ompl_mgs
