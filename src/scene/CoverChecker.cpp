#include "CoverChecker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "PaddedGeometry.h"

namespace ompl_mgs
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        /// The cover a padded mesh is checked as: its fine spheres grown by the padding (paddedSpheres) are
        /// the geometry, so each is a leaf and its own inner ball; a coarse sphere encloses its grown
        /// children.
        BodyCover paddedSphereCover(const BodyCover& cover, double padding)
        {
            BodyCover padded;
            padded.interior = BodyCover::Interior::Solid;
            padded.bound.center = cover.bound.center;
            const std::vector<CoverSphere> leaves = paddedSpheres(cover, padding);
            padded.fine = leaves;
            padded.fineBegin = cover.fineBegin;
            for (std::size_t i = 0; i < cover.coarse.size(); ++i)
            {
                CoverSphere parent{cover.coarse[i].center, 0.0, 0.0};
                for (int f = cover.fineBegin[i]; f < cover.fineBegin[i + 1]; ++f)
                {
                    const CoverSphere& leaf = leaves[static_cast<std::size_t>(f)];
                    parent.radius =
                        std::max(parent.radius, (leaf.center - parent.center).norm() + leaf.radius);
                    padded.bound.radius = std::max(padded.bound.radius,
                                                   (leaf.center - cover.bound.center).norm() + leaf.radius);
                }
                parent.radius = parent.radius * (1.0 + 1e-12) + 1e-12;
                padded.coarse.push_back(parent);
            }
            padded.bound.radius = padded.bound.radius * (1.0 + 1e-12) + 1e-12;
            padded.method = "padded spheres";
            return padded;
        }
    }  // namespace

    CoverChecker::CoverChecker(const RobotModel& model, const std::vector<Body>& bodies,
                               const std::vector<std::pair<int, int>>& selfPairs, double padding,
                               std::shared_ptr<const CollisionWorld> world,
                               const std::vector<int>& groupVariables)
        : worldBodies_(std::move(world))
    {
        fineBegin_.push_back(0);
        selfTreeOfBody_.assign(bodies.size(), -1);
        for (std::size_t b = 0; b < bodies.size(); ++b)
        {
            const Body& body = bodies[b];
            const LinkGeometry& shape = model.collisionGeometry(
                static_cast<std::size_t>(body.link))[static_cast<std::size_t>(body.geometry)];
            const BodyCover& own =
                model.cover(static_cast<std::size_t>(body.link), static_cast<std::size_t>(body.geometry));
            const bool convex = own.interior == BodyCover::Interior::Solid;
            const int selfTree = addTree(own, shape.origin, body.link, convex);
            selfTreeOfBody_[b] = selfTree;
            if (!body.moving)
                continue;
            int worldTree = selfTree;
            if (padding > 0.0)
            {
                if (const auto grown = grownPrimitive(*shape.geometry, padding))
                    worldTree = addTree(computeBodyCover(*grown), shape.origin, body.link, true);
                else
                    worldTree = addTree(paddedSphereCover(own, padding), shape.origin, body.link, false);
            }
            world_.push_back({static_cast<int>(b), worldTree});
        }
        for (const auto& [a, b] : selfPairs)
        {
            SelfEntry entry{a, b, selfTreeOfBody_[static_cast<std::size_t>(a)],
                            selfTreeOfBody_[static_cast<std::size_t>(b)], false};
            const Tree& ta = trees_[static_cast<std::size_t>(entry.treeA)];
            const Tree& tb = trees_[static_cast<std::size_t>(entry.treeB)];
            const bool closedA = ta.interior == BodyCover::Interior::ClosedSurface;
            const bool closedB = tb.interior == BodyCover::Interior::ClosedSurface;
            entry.provable = ta.convex || tb.convex ||
                             (closedA && closedB && (ta.connectedSurface || tb.connectedSurface));
            self_.push_back(entry);
        }

        // Link level: world entries come in body order, so each moving link's are contiguous.
        for (std::size_t e = 0; e < world_.size();)
        {
            const int link = trees_[static_cast<std::size_t>(world_[e].tree)].link;
            std::vector<int> trees;
            std::size_t last = e;
            for (; last < world_.size() && trees_[static_cast<std::size_t>(world_[last].tree)].link == link;
                 ++last)
                trees.push_back(world_[last].tree);
            LinkBound bound = linkBound(trees);
            bound.first = static_cast<int>(e);
            bound.last = static_cast<int>(last);
            worldLinks_.push_back(bound);
            e = last;
        }
        // Self pairs come grouped by link pair (RobotValidityChecker lists them link pair by link pair).
        std::vector<int> selfLinkOf(model.linkCount(), -1);
        const auto selfLink = [&](int link)
        {
            int& index = selfLinkOf[static_cast<std::size_t>(link)];
            if (index < 0)
            {
                std::vector<int> trees;
                for (std::size_t b = 0; b < bodies.size(); ++b)
                    if (bodies[b].link == link)
                        trees.push_back(selfTreeOfBody_[b]);
                index = static_cast<int>(selfLinks_.size());
                selfLinks_.push_back(linkBound(trees));
            }
            return index;
        };
        for (std::size_t p = 0; p < self_.size();)
        {
            const int la = bodies[static_cast<std::size_t>(self_[p].a)].link;
            const int lb = bodies[static_cast<std::size_t>(self_[p].b)].link;
            std::size_t last = p;
            while (last < self_.size() && bodies[static_cast<std::size_t>(self_[last].a)].link == la &&
                   bodies[static_cast<std::size_t>(self_[last].b)].link == lb)
                ++last;
            linkPairs_.push_back({selfLink(la), selfLink(lb), static_cast<int>(p), static_cast<int>(last)});
            p = last;
        }

        // Robot geometry stays within the reach of its links from the root (the planning frame's origin).
        double reach = 0.0;
        for (const Tree& t : trees_)
            reach = std::max(reach, model.reachRadius(model.linkName(static_cast<std::size_t>(t.link))) +
                                        t.bound.center.norm() + t.bound.radius);
        const Eigen::Vector3d extent = Eigen::Vector3d::Constant(std::isfinite(reach) ? reach + 0.01 : 1e9);
        grid_ = std::make_unique<const WorldDistanceGrid>(*worldBodies_, -extent, extent);
        for (std::size_t o = 0; o < grid_->obstacleCount(); ++o)
        {
            OrientedBox box;
            grid_->obstacle(o).boundingBox(box.rotation, box.centre, box.half);
            obstacleBoxes_.push_back(box);
        }
        computeMotionBounds(model, groupVariables);
    }

    int CoverChecker::addTree(const BodyCover& cover, const Eigen::Isometry3d& origin, int link, bool convex)
    {
        Tree t;
        t.link = link;
        t.interior = cover.interior;
        t.convex = convex;
        t.connectedSurface = cover.connectedSurface;
        t.bound = {origin * cover.bound.center, cover.bound.radius, 0.0};
        t.boundSlot = slots_++;
        t.surfaceBegin = static_cast<int>(surface_.size());
        for (const Eigen::Vector3d& p : cover.surfacePoints)
        {
            surface_.push_back(origin * p);
            surfaceSlot_.push_back(slots_++);
        }
        t.surfaceEnd = static_cast<int>(surface_.size());
        t.hasBox = cover.hasBox;
        t.box.rotation = origin.linear() * cover.boxRotation;
        t.box.centre = origin * cover.boxCenter;
        t.box.half = cover.boxHalf;
        t.coarseBegin = static_cast<int>(coarse_.size());
        for (std::size_t i = 0; i < cover.coarse.size(); ++i)
        {
            const CoverSphere& s = cover.coarse[i];
            coarse_.push_back({origin * s.center, s.radius, s.innerRadius});
            coarseSlot_.push_back(slots_++);
            for (int f = cover.fineBegin[i]; f < cover.fineBegin[i + 1]; ++f)
            {
                const CoverSphere& child = cover.fine[static_cast<std::size_t>(f)];
                fine_.push_back({origin * child.center, child.radius, child.innerRadius});
                fineSlot_.push_back(slots_++);
            }
            fineBegin_.push_back(static_cast<int>(fine_.size()));
            // Fine spheres cover the coarse one's part of the surface but may stick out of it.
            double reach = coarse_.back().radius;
            for (int f = fineBegin_[fineBegin_.size() - 2]; f < fineBegin_.back(); ++f)
            {
                const CoverSphere& child = fine_[static_cast<std::size_t>(f)];
                reach = std::max(reach, (child.center - coarse_.back().center).norm() + child.radius);
            }
            childReach_.push_back(reach * (1.0 + 1e-12) + 1e-12);
        }
        t.coarseEnd = static_cast<int>(coarse_.size());
        trees_.push_back(t);
        return static_cast<int>(trees_.size()) - 1;
    }

    CoverChecker::LinkBound CoverChecker::linkBound(const std::vector<int>& trees)
    {
        LinkBound bound{trees_[static_cast<std::size_t>(trees.front())].link, {}, slots_++, 0, 0};
        for (const int t : trees)
            bound.bound.center +=
                trees_[static_cast<std::size_t>(t)].bound.center / static_cast<double>(trees.size());
        for (const int t : trees)
        {
            const CoverSphere& b = trees_[static_cast<std::size_t>(t)].bound;
            bound.bound.radius =
                std::max(bound.bound.radius, (b.center - bound.bound.center).norm() + b.radius);
        }
        bound.bound.radius = bound.bound.radius * (1.0 + 1e-12) + 1e-12;
        return bound;
    }

    void CoverChecker::prepare(Work& work) const
    {
        work.centres.assign(static_cast<std::size_t>(slots_), Eigen::Vector3d::Zero());
        work.stamps.assign(static_cast<std::size_t>(slots_), 0);
        work.stamp = 0;
        work.lastContactLink = work.lastContactPair = -1;
        work.worldUndecided.clear();
        work.worldUndecided.reserve(world_.size() * grid_->obstacleCount());
        work.selfUndecided.clear();
        work.selfUndecided.reserve(self_.size());
        work.obstacleMark.assign(grid_->obstacleCount(), 0);
        work.mark = 0;
        work.selfLinkCentres.assign(selfLinks_.size(), Eigen::Vector3d::Zero());
        work.worldLinkCentres.assign(worldLinks_.size(), Eigen::Vector3d::Zero());
    }

    OrientedBox CoverChecker::placed(const Tree& t, const Eigen::Isometry3d& pose)
    {
        return {pose.linear() * t.box.rotation, pose * t.box.centre, t.box.half};
    }

    double CoverChecker::boxGap(const OrientedBox& box, int obstacle) const
    {
        const ObstacleShape& o = grid_->obstacle(static_cast<std::size_t>(obstacle));
        if (o.kind() == ObstacleShape::Kind::Sphere)
            return boxPointDistance(box, o.position()) - o.radius();
        return boxSeparation(box, obstacleBoxes_[static_cast<std::size_t>(obstacle)]);
    }

    bool CoverChecker::decide(Work& work, const Eigen::Isometry3d* linkPoses, const Query& query) const
    {
        ++work.stamp;
        work.worldUndecided.clear();
        work.selfUndecided.clear();
        const auto target = [](const double* targets, int i)
        {
            return targets ? targets[i] : 0.0;
        };
        const auto active = [](const std::uint8_t* flags, int i)
        {
            return !flags || flags[i];
        };
        // Link bounds in one pass; the world's cells are fetched while the self pairs are tested.
        for (std::size_t l = 0; l < worldLinks_.size(); ++l)
        {
            const LinkBound& link = worldLinks_[l];
            const Eigen::Isometry3d& pose = linkPoses[link.link];
            work.worldLinkCentres[l] = pose.linear() * link.bound.center + pose.translation();
            grid_->prefetch(work.worldLinkCentres[l]);
        }
        for (std::size_t l = 0; l < selfLinks_.size(); ++l)
        {
            const LinkBound& link = selfLinks_[l];
            const Eigen::Isometry3d& pose = linkPoses[link.link];
            work.selfLinkCentres[l] = pose.linear() * link.bound.center + pose.translation();
        }
        // One moving link against the world, and one link pair: false on a proven contact.
        const auto worldLink = [&](std::size_t l)
        {
            const LinkBound& link = worldLinks_[l];
            double most = -kInfinity;
            for (int e = link.first; e < link.last; ++e)
                if (active(query.worldActive, e))
                    most = std::max(most, target(query.worldTarget, e));
            if (most == -kInfinity)
                return true;
            const double gap = grid_->lookup(work.worldLinkCentres[l]).lowerBound - link.bound.radius;
            if (gap > most + kMargin)
            {
                if (query.worldClearance)
                    for (int e = link.first; e < link.last; ++e)
                        query.worldClearance[e] = gap;
                return true;
            }
            for (int e = link.first; e < link.last; ++e)
            {
                if (!active(query.worldActive, e))
                    continue;
                const double clearance = worldClearance(work, linkPoses, static_cast<std::size_t>(e),
                                                        target(query.worldTarget, e));
                if (clearance == -kInfinity)
                    return false;
                if (query.worldClearance)
                    query.worldClearance[e] = clearance;
            }
            return true;
        };
        const auto linkPair = [&](std::size_t pairIndex)
        {
            const LinkPair& lp = linkPairs_[pairIndex];
            double most = -kInfinity;
            for (int p = lp.first; p < lp.last; ++p)
                if (active(query.selfActive, p))
                    most = std::max(most, target(query.selfTarget, p));
            if (most == -kInfinity)
                return true;
            const LinkBound& la = selfLinks_[static_cast<std::size_t>(lp.boundA)];
            const LinkBound& lb = selfLinks_[static_cast<std::size_t>(lp.boundB)];
            const Eigen::Vector3d& ca = work.selfLinkCentres[static_cast<std::size_t>(lp.boundA)];
            const Eigen::Vector3d& cb = work.selfLinkCentres[static_cast<std::size_t>(lp.boundB)];
            const double reach = la.bound.radius + lb.bound.radius + most + kMargin;
            const double d2 = (ca - cb).squaredNorm();
            if (d2 > reach * reach)
            {
                if (query.selfClearance)
                {
                    const double gap = std::sqrt(d2) - la.bound.radius - lb.bound.radius;
                    for (int p = lp.first; p < lp.last; ++p)
                        query.selfClearance[p] = gap;
                }
                return true;
            }
            for (int p = lp.first; p < lp.last; ++p)
            {
                if (!active(query.selfActive, p))
                    continue;
                const double clearance =
                    selfClearance(work, linkPoses, static_cast<std::size_t>(p), target(query.selfTarget, p),
                                  query.selfClearance != nullptr);
                if (clearance == -kInfinity)
                    return false;
                if (query.selfClearance)
                    query.selfClearance[p] = clearance;
            }
            return true;
        };
        // A plain check (a verdict, no clearances) tests the link and the link pair of the last contact
        // this scratch proved first: successive states of a planner are close, and so are their contacts.
        // Only the order changes, so the verdict does not (the undecided pairs are FCL's in any order).
        const bool plain = !query.worldClearance && !query.selfClearance && !query.worldActive &&
                           !query.selfActive && !query.worldTarget && !query.selfTarget;
        const int hintLink = plain ? work.lastContactLink : -1;
        const int hintPair = plain ? work.lastContactPair : -1;
        if (hintLink >= 0 && !worldLink(static_cast<std::size_t>(hintLink)))
            return false;
        if (hintPair >= 0 && !linkPair(static_cast<std::size_t>(hintPair)))
            return false;
        // The world first (in cluttered scenes most contacts are there), then the link pairs: far apart,
        // every body pair of them is.
        for (std::size_t l = 0; l < worldLinks_.size(); ++l)
            if (static_cast<int>(l) != hintLink && !worldLink(l))
            {
                if (plain)
                    work.lastContactLink = static_cast<int>(l);
                return false;
            }
        for (std::size_t p = 0; p < linkPairs_.size(); ++p)
            if (static_cast<int>(p) != hintPair && !linkPair(p))
            {
                if (plain)
                    work.lastContactPair = static_cast<int>(p);
                return false;
            }
        return true;
    }

    double CoverChecker::worldEntryClearance(Work& work, const Eigen::Isometry3d* linkPoses,
                                             std::size_t entry, double target) const
    {
        const std::size_t undecided = work.worldUndecided.size();
        const double clearance = worldClearance(work, linkPoses, entry, target);
        work.worldUndecided.resize(undecided);
        return clearance;
    }

    double CoverChecker::selfPairClearance(Work& work, const Eigen::Isometry3d* linkPoses, std::size_t pair,
                                           double target) const
    {
        const std::size_t undecided = work.selfUndecided.size();
        const double clearance = selfClearance(work, linkPoses, pair, target, true);
        work.selfUndecided.resize(undecided);
        return clearance;
    }

    bool CoverChecker::worldContact(const Tree& t, const Eigen::Vector3d& boundCentre,
                                    const Eigen::Vector3d& c, double inner, int obstacle) const
    {
        const ObstacleShape& o = grid_->obstacle(static_cast<std::size_t>(obstacle));
        switch (t.interior)
        {
            case BodyCover::Interior::Solid:
                // The inner ball lies in the body's solid: a deep overlap of it is one of the solids.
                return o.overlapsBall(c, inner, kMargin);
            case BodyCover::Interior::ClosedSurface:
                // FCL sees the mesh's triangles: the (convex) obstacle reaches deep inside the mesh's volume
                // and, deep too, beyond the body's bounding sphere, so it crosses a triangle.
                return o.overlapsBall(c, inner, kMargin) &&
                       o.farthestDeepPoint(boundCentre, kMargin) > t.bound.radius + kMargin;
            case BodyCover::Interior::OpenSurface:
                return false;
        }
        return false;
    }

    double CoverChecker::worldClearance(Work& work, const Eigen::Isometry3d* linkPoses, std::size_t entry,
                                        double target) const
    {
        const Tree& t = trees_[static_cast<std::size_t>(world_[entry].tree)];
        const Eigen::Isometry3d& pose = linkPoses[t.link];
        const Eigen::Vector3d boundCentre = centre(work, t.boundSlot, pose, t.bound.center);
        const WorldDistanceGrid::Lookup whole = grid_->lookup(boundCentre);
        if (whole.lowerBound - t.bound.radius > target + kMargin)
            return whole.lowerBound - t.bound.radius;

        ++work.mark;
        const int body = world_[entry].body;
        bool boxPlaced = false;
        OrientedBox box;
        // A pair the spheres leave open: a surface point of the body deep in a solid obstacle proves the
        // contact (true); the body's box, if it keeps clear, decides it free; else it is left to FCL.
        const auto undecided = [&](int obstacle)
        {
            if (work.obstacleMark[static_cast<std::size_t>(obstacle)] == work.mark)
                return false;
            work.obstacleMark[static_cast<std::size_t>(obstacle)] = work.mark;
            const ObstacleShape& shape = grid_->obstacle(static_cast<std::size_t>(obstacle));
            if (shape.solid())
                for (int k = t.surfaceBegin; k < t.surfaceEnd; ++k)
                    if (shape.distance(centre(work, surfaceSlot_[static_cast<std::size_t>(k)], pose,
                                              surface_[static_cast<std::size_t>(k)])) < -kMargin)
                        return true;
            if (t.hasBox)
            {
                if (!boxPlaced)
                {
                    box = placed(t, pose);
                    boxPlaced = true;
                }
                if (boxGap(box, obstacle) > kMargin)
                    return false;
            }
            work.worldUndecided.emplace_back(body, obstacle);
            return false;
        };
        const double band = grid_->band();
        double clearance = kInfinity;
        // One sphere against its block's obstacles: its clearance, -infinity on a proven contact; when leaf,
        // obstacles it touches are left to FCL.
        const auto sphere = [&](const Eigen::Vector3d& c, const CoverSphere& s, bool leaf,
                                const WorldDistanceGrid::Lookup& near)
        {
            double best = band - s.radius;
            for (const int* o = near.first; o != near.last; ++o)
            {
                const double d = grid_->obstacle(static_cast<std::size_t>(*o)).distance(c, band);
                if (d < s.innerRadius - kMargin && worldContact(t, boundCentre, c, s.innerRadius, *o))
                    return -kInfinity;
                if (leaf && d - s.radius <= kMargin && undecided(*o))
                    return -kInfinity;
                best = std::min(best, d - s.radius);
            }
            return best;
        };
        for (int i = t.coarseBegin; i < t.coarseEnd; ++i)
        {
            const CoverSphere& s = coarse_[static_cast<std::size_t>(i)];
            const Eigen::Vector3d& c = centre(work, coarseSlot_[static_cast<std::size_t>(i)], pose, s.center);
            const WorldDistanceGrid::Lookup near = grid_->lookup(c);
            if (near.lowerBound - s.radius > target + kMargin)
            {
                clearance = std::min(clearance, near.lowerBound - s.radius);
                continue;
            }
            const bool leaf =
                fineBegin_[static_cast<std::size_t>(i)] == fineBegin_[static_cast<std::size_t>(i) + 1];
            const double coarse = sphere(c, s, leaf, near);
            if (coarse == -kInfinity)
                return -kInfinity;
            if (leaf || coarse > target + kMargin)
            {
                clearance = std::min(clearance, coarse);
                continue;
            }
            // Branch and bound (as in selfClearance): the obstacles are at least coarse + radius from the
            // centre, so no child comes closer than that less the children's reach.
            if (clearance > kMargin &&
                coarse + s.radius - childReach_[static_cast<std::size_t>(i)] >= clearance)
                continue;
            for (int f = fineBegin_[static_cast<std::size_t>(i)];
                 f < fineBegin_[static_cast<std::size_t>(i) + 1]; ++f)
            {
                const CoverSphere& child = fine_[static_cast<std::size_t>(f)];
                const Eigen::Vector3d& cf =
                    centre(work, fineSlot_[static_cast<std::size_t>(f)], pose, child.center);
                const WorldDistanceGrid::Lookup nearChild = grid_->lookup(cf);
                if (nearChild.lowerBound - child.radius > target + kMargin)
                {
                    clearance = std::min(clearance, nearChild.lowerBound - child.radius);
                    continue;
                }
                const double fine = sphere(cf, child, true, nearChild);
                if (fine == -kInfinity)
                    return -kInfinity;
                clearance = std::min(clearance, fine);
            }
        }
        return clearance;
    }

    bool CoverChecker::solidLeavesMesh(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& solid,
                                       const Tree& mesh) const
    {
        // The solid reaches deep into the mesh's volume (the overlap that called this) and, deep too (one
        // of its inner balls), beyond the mesh's bounding sphere; being convex, it crosses a triangle.
        const Eigen::Vector3d& meshCentre =
            centre(work, mesh.boundSlot, linkPoses[mesh.link], mesh.bound.center);
        for (int k = solid.coarseBegin; k < solid.coarseEnd; ++k)
        {
            const CoverSphere& s = coarse_[static_cast<std::size_t>(k)];
            if (s.innerRadius <= kMargin)
                continue;
            const Eigen::Vector3d& c =
                centre(work, coarseSlot_[static_cast<std::size_t>(k)], linkPoses[solid.link], s.center);
            if ((c - meshCentre).norm() + s.innerRadius - kMargin > mesh.bound.radius + kMargin)
                return true;
        }
        return false;
    }

    bool CoverChecker::surfaceInside(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& a,
                                     const Tree& b, bool& beyond) const
    {
        // Inner balls of b (coarse, and the fine ones under a coarse sphere the point is in) against a's
        // surface points within b's bound; beyond: whether one of a's points is outside b's bound.
        const Eigen::Isometry3d& poseA = linkPoses[a.link];
        const Eigen::Isometry3d& poseB = linkPoses[b.link];
        const Eigen::Vector3d& boundB = centre(work, b.boundSlot, poseB, b.bound.center);
        const double far = b.bound.radius + kMargin;
        bool in = false;
        beyond = false;
        const auto deepIn = [&](const Eigen::Vector3d& p, const CoverSphere& s, int slot)
        {
            const double deep = s.innerRadius - kMargin;
            return deep > 0.0 && (p - centre(work, slot, poseB, s.center)).squaredNorm() < deep * deep;
        };
        for (int k = a.surfaceBegin; k < a.surfaceEnd && !(in && beyond); ++k)
        {
            const Eigen::Vector3d& p = centre(work, surfaceSlot_[static_cast<std::size_t>(k)], poseA,
                                              surface_[static_cast<std::size_t>(k)]);
            if ((p - boundB).squaredNorm() > far * far)
            {
                beyond = true;
                continue;
            }
            for (int j = b.coarseBegin; !in && j < b.coarseEnd; ++j)
            {
                const CoverSphere& s = coarse_[static_cast<std::size_t>(j)];
                const int slot = coarseSlot_[static_cast<std::size_t>(j)];
                if (deepIn(p, s, slot))
                {
                    in = true;
                    break;
                }
                if ((p - centre(work, slot, poseB, s.center)).squaredNorm() > s.radius * s.radius)
                    continue;
                for (int f = fineBegin_[static_cast<std::size_t>(j)];
                     !in && f < fineBegin_[static_cast<std::size_t>(j) + 1]; ++f)
                    in =
                        deepIn(p, fine_[static_cast<std::size_t>(f)], fineSlot_[static_cast<std::size_t>(f)]);
            }
        }
        return in;
    }

    bool CoverChecker::meshCrossesMesh(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& a,
                                       const Tree& b) const
    {
        // a's triangles are connected, one of a's surface points is deep inside b's closed volume and another
        // is outside b's bounding sphere: a path over a's triangles between them crosses b's triangles.
        if (a.interior == BodyCover::Interior::Solid || !a.connectedSurface ||
            b.interior != BodyCover::Interior::ClosedSurface)
            return false;
        bool beyond = false;
        const bool in = surfaceInside(work, linkPoses, a, b, beyond);
        return in && beyond;
    }

    bool CoverChecker::surfaceContact(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& ta,
                                      const Tree& tb) const
    {
        // A point FCL tests of one body (its triangles, or its solid) deep inside the other's solid.
        bool beyond = false;
        if (tb.convex && surfaceInside(work, linkPoses, ta, tb, beyond))
            return true;
        if (ta.convex && surfaceInside(work, linkPoses, tb, ta, beyond))
            return true;
        return meshCrossesMesh(work, linkPoses, ta, tb) || meshCrossesMesh(work, linkPoses, tb, ta);
    }

    bool CoverChecker::selfContact(Work& work, const Eigen::Isometry3d* linkPoses, const Tree& ta,
                                   const Tree& tb, const Eigen::Vector3d& ca, double innerA,
                                   const Eigen::Vector3d& cb, double innerB) const
    {
        const double overlap = innerA + innerB - 2.0 * kMargin;
        if (!(overlap > 0.0) || (ca - cb).squaredNorm() >= overlap * overlap)
            return false;
        if (ta.convex && tb.convex)
            return true;  // two solids overlapping by the margin
        const bool closedA = ta.interior == BodyCover::Interior::ClosedSurface;
        const bool closedB = tb.interior == BodyCover::Interior::ClosedSurface;
        if (closedA && tb.convex)
            return solidLeavesMesh(work, linkPoses, tb, ta);
        if (closedB && ta.convex)
            return solidLeavesMesh(work, linkPoses, ta, tb);
        if (closedA && closedB)
            return meshCrossesMesh(work, linkPoses, ta, tb) || meshCrossesMesh(work, linkPoses, tb, ta);
        return false;
    }

    double CoverChecker::selfClearance(Work& work, const Eigen::Isometry3d* linkPoses, std::size_t pair,
                                       double target, bool wantClearance) const
    {
        const SelfEntry& entry = self_[pair];
        const Tree& ta = trees_[static_cast<std::size_t>(entry.treeA)];
        const Tree& tb = trees_[static_cast<std::size_t>(entry.treeB)];
        const Eigen::Isometry3d& poseA = linkPoses[ta.link];
        const Eigen::Isometry3d& poseB = linkPoses[tb.link];
        const double slack = target + kMargin;
        const Eigen::Vector3d& boundA = centre(work, ta.boundSlot, poseA, ta.bound.center);
        const Eigen::Vector3d& boundB = centre(work, tb.boundSlot, poseB, tb.bound.center);
        {
            const double reach = ta.bound.radius + tb.bound.radius + slack;
            const double d2 = (boundA - boundB).squaredNorm();
            if (d2 > reach * reach)
                return wantClearance ? std::sqrt(d2) - ta.bound.radius - tb.bound.radius : kInfinity;
        }

        double clearance = kInfinity;
        bool undecided = false;
        int proof =
            entry.provable ? -1 : 0;  // -1 not tried yet, 0 failed (a proof does not depend on the spheres)
        const auto contact =
            [&](const Eigen::Vector3d& ci, double innerI, const Eigen::Vector3d& cj, double innerJ)
        {
            if (proof != -1 || innerI <= kMargin || innerJ <= kMargin)
                return false;
            const double overlap = innerI + innerJ - 2.0 * kMargin;
            if ((ci - cj).squaredNorm() >= overlap * overlap)
                return false;
            proof = selfContact(work, linkPoses, ta, tb, ci, innerI, cj, innerJ) ? 1 : 0;
            return proof == 1;
        };
        // The gap of two spheres when it is needed (clearance wanted, or not clearly apart).
        const auto gap = [&](double d2, double ri, double rj, bool& apart)
        {
            const double reach = ri + rj + slack;
            apart = d2 > reach * reach;
            return apart && !wantClearance ? kInfinity : std::sqrt(d2) - ri - rj;
        };
        // The spheres under coarse sphere i: its fine children, or itself when it has none.
        struct Span
        {
            const CoverSphere* spheres;
            const int* slots;
            int count;
        };
        const auto children = [&](int i)
        {
            const int first = fineBegin_[static_cast<std::size_t>(i)],
                      last = fineBegin_[static_cast<std::size_t>(i) + 1];
            if (first == last)
                return Span{&coarse_[static_cast<std::size_t>(i)], &coarseSlot_[static_cast<std::size_t>(i)],
                            1};
            return Span{&fine_[static_cast<std::size_t>(first)], &fineSlot_[static_cast<std::size_t>(first)],
                        last - first};
        };
        for (int i = ta.coarseBegin; i < ta.coarseEnd; ++i)
        {
            const CoverSphere& si = coarse_[static_cast<std::size_t>(i)];
            const Eigen::Vector3d& ci =
                centre(work, coarseSlot_[static_cast<std::size_t>(i)], poseA, si.center);
            bool apart = false;
            // Against b's bound first: a coarse sphere far from all of b needs no pair tests.
            const double toB = gap((ci - boundB).squaredNorm(), si.radius, tb.bound.radius, apart);
            if (apart)
            {
                clearance = std::min(clearance, toB);
                continue;
            }
            for (int j = tb.coarseBegin; j < tb.coarseEnd; ++j)
            {
                const CoverSphere& sj = coarse_[static_cast<std::size_t>(j)];
                const Eigen::Vector3d& cj =
                    centre(work, coarseSlot_[static_cast<std::size_t>(j)], poseB, sj.center);
                const double d2 = (ci - cj).squaredNorm();
                if (contact(ci, si.innerRadius, cj, sj.innerRadius))
                    return -kInfinity;
                const double g = gap(d2, si.radius, sj.radius, apart);
                if (apart)
                {
                    clearance = std::min(clearance, g);
                    continue;
                }
                // Branch and bound: once the clearance so far is above the margin (nothing undecided, no
                // contact), children that cannot come closer than it change nothing, so the answer is the
                // one of testing every pair.
                const bool bounded = clearance > kMargin;
                const double reachJ = childReach_[static_cast<std::size_t>(j)];
                if (bounded)
                {
                    const double most = childReach_[static_cast<std::size_t>(i)] + reachJ + clearance;
                    if (d2 >= most * most)
                        continue;
                }
                const Span fa = children(i), fb = children(j);
                for (int k = 0; k < fa.count; ++k)
                {
                    const Eigen::Vector3d& ck = centre(work, fa.slots[k], poseA, fa.spheres[k].center);
                    if (bounded)
                    {
                        const double most = fa.spheres[k].radius + reachJ + clearance;
                        if ((ck - cj).squaredNorm() >= most * most)
                            continue;
                    }
                    for (int l = 0; l < fb.count; ++l)
                    {
                        const Eigen::Vector3d& cl = centre(work, fb.slots[l], poseB, fb.spheres[l].center);
                        if (contact(ck, fa.spheres[k].innerRadius, cl, fb.spheres[l].innerRadius))
                            return -kInfinity;
                        const double d =
                            std::sqrt((ck - cl).squaredNorm()) - fa.spheres[k].radius - fb.spheres[l].radius;
                        undecided = undecided || d <= kMargin;
                        clearance = std::min(clearance, d);
                    }
                }
            }
        }
        if (undecided && entry.provable && proof != 1 && surfaceContact(work, linkPoses, ta, tb))
            return -kInfinity;
        if (undecided && (ta.hasBox || tb.hasBox))
        {
            // Boxes, when the bodies have them, decide what their spheres could not: box against box, or a
            // box against the other body's finest spheres.
            // The gap between one body's box and the other's finest spheres.
            const auto boxToLeaves = [&](const Tree& boxed, const Eigen::Isometry3d& boxPose,
                                         const Tree& other, const Eigen::Isometry3d& otherPose)
            {
                const OrientedBox box = placed(boxed, boxPose);
                double gapToBox = kInfinity;
                for (int i = other.coarseBegin; i < other.coarseEnd && gapToBox > kMargin; ++i)
                {
                    const Span leaves = children(i);
                    for (int k = 0; k < leaves.count; ++k)
                        gapToBox =
                            std::min(gapToBox, boxPointDistance(box, centre(work, leaves.slots[k], otherPose,
                                                                            leaves.spheres[k].center)) -
                                                   leaves.spheres[k].radius);
                }
                return gapToBox;
            };
            double apart = -kInfinity;
            if (ta.hasBox && tb.hasBox)
                apart = boxSeparation(placed(ta, poseA), placed(tb, poseB));
            if (ta.hasBox && !(apart > kMargin))
                apart = std::max(apart, boxToLeaves(ta, poseA, tb, poseB));
            if (tb.hasBox && !(apart > kMargin))
                apart = std::max(apart, boxToLeaves(tb, poseB, ta, poseA));
            undecided = !(apart > kMargin);
        }
        if (undecided)
            work.selfUndecided.push_back(static_cast<int>(pair));
        return clearance;
    }

    void CoverChecker::motionSuffix(const double* steps, double* out) const
    {
        for (const auto& [first, last] : treeTerms_)
        {
            double later = 0.0;
            for (int q = last - 1; q >= first; --q)
            {
                const MotionTerm& term = terms_[static_cast<std::size_t>(q)];
                out[q] = later;
                if (steps[term.variable] != 0.0)  // an unmoved joint adds nothing, even an unbounded one
                    later += steps[term.variable] * term.global;
            }
        }
    }

    void CoverChecker::treeLevers(int tree, const Eigen::Isometry3d* linkPoses, double* out) const
    {
        const Tree& t = trees_[static_cast<std::size_t>(tree)];
        const Eigen::Vector3d centre = linkPoses[t.link] * t.bound.center;
        const auto [first, last] = treeTerms_[static_cast<std::size_t>(tree)];
        for (int q = first; q < last; ++q)
        {
            const int a = terms_[static_cast<std::size_t>(q)].axis;
            if (a < 0)
                continue;
            const Axis& axis = axes_[static_cast<std::size_t>(a)];
            const Eigen::Isometry3d& child = linkPoses[axis.childLink];
            out[q] = (centre - child.translation()).cross(child.linear() * axis.axis).norm() + t.bound.radius;
        }
    }

    double CoverChecker::localMotion(const TermSpan& part, const double* l0, const double* l1,
                                     const double* steps, const double* suffix, double span) const
    {
        double motion = 0.0;
        for (int q = part.begin; q < part.end; ++q)
        {
            const MotionTerm& term = terms_[static_cast<std::size_t>(q)];
            const double step = steps[term.variable];
            if (step == 0.0)
                continue;
            double share = term.global;
            if (term.axis >= 0)
                share = std::min(share, term.multiplier * (std::min(l0[q], l1[q]) + span * suffix[q]));
            motion += step * share;
        }
        return motion;
    }

    void CoverChecker::computeMotionBounds(const RobotModel& model, const std::vector<int>& groupVariables)
    {
        variables_ = groupVariables.size();
        std::vector<int> groupIndex(model.variableCount(), -1);
        for (std::size_t k = 0; k < groupVariables.size(); ++k)
            groupIndex[static_cast<std::size_t>(groupVariables[k])] = static_cast<int>(k);

        // The joints from the root down to a link, root first.
        const auto path = [&](int link)
        {
            std::vector<int> joints;
            for (int j = model.parentJointOfLink(static_cast<std::size_t>(link)); j >= 0;
                 j = model.parentJointOfLink(
                     static_cast<std::size_t>(model.joint(static_cast<std::size_t>(j)).parentLink)))
                joints.push_back(j);
            std::reverse(joints.begin(), joints.end());
            return joints;
        };
        // The variable a one-variable joint follows and the multiplier (mimic chains composed).
        const auto driver = [&](int j, double& multiplier)
        {
            multiplier = 1.0;
            const Joint* joint = &model.joint(static_cast<std::size_t>(j));
            for (std::size_t steps = 0; joint->mimicJoint >= 0 && steps <= model.jointCount(); ++steps)
            {
                multiplier *= joint->mimicMultiplier;
                joint = &model.joint(static_cast<std::size_t>(joint->mimicJoint));
            }
            return joint->firstVariable;
        };
        // How far a prismatic (or planar) joint can shift what follows it.
        const auto travel = [&](int j)
        {
            const Joint& joint = model.joint(static_cast<std::size_t>(j));
            if (joint.type == JointType::Floating)
                return kInfinity;
            if (joint.type == JointType::Planar)
            {
                const auto v = static_cast<std::size_t>(joint.firstVariable);
                return std::hypot(
                    std::max(std::abs(model.variableLower(v)), std::abs(model.variableUpper(v))),
                    std::max(std::abs(model.variableLower(v + 1)), std::abs(model.variableUpper(v + 1))));
            }
            if (joint.type != JointType::Prismatic)
                return 0.0;
            double m = 1.0;
            const auto v = static_cast<std::size_t>(driver(j, m));
            return std::abs(m) * std::max(std::abs(model.variableLower(v)), std::abs(model.variableUpper(v)));
        };
        // The axis slot of a joint that turns what follows it about an axis (revolute, continuous, planar).
        std::vector<int> slotOfJoint(model.jointCount(), -1);
        const auto axisSlot = [&](int j)
        {
            int& slot = slotOfJoint[static_cast<std::size_t>(j)];
            if (slot < 0)
            {
                const Joint& joint = model.joint(static_cast<std::size_t>(j));
                slot = static_cast<int>(axes_.size());
                axes_.push_back({joint.childLink, joint.axis});
            }
            return slot;
        };
        // Appends to terms_ the motion bound of sphere (centre, radius) of link through joint path[index].
        const auto contribute = [&](const std::vector<int>& joints, std::size_t index, int link,
                                    const CoverSphere& sphere)
        {
            const int j = joints[index];
            const Joint& joint = model.joint(static_cast<std::size_t>(j));
            const auto add = [&](int variable, double value, int axis = -1, double multiplier = 1.0)
            {
                if (variable < 0)
                    return;
                const int k = groupIndex[static_cast<std::size_t>(variable)];
                if (k >= 0)
                    terms_.push_back({k, axis, value, multiplier});
            };
            // Distance bound from the joint's axis (through its frame's origin) to any point of the sphere.
            const auto axisDistance = [&]()
            {
                const Eigen::Vector3d& axis = joint.axis;
                const auto perpendicular = [&](const Eigen::Vector3d& v)
                {
                    return (v - v.dot(axis) * axis).norm();
                };
                if (joint.childLink == link)
                    return perpendicular(sphere.center) + sphere.radius;
                double d = perpendicular(
                    model.joint(static_cast<std::size_t>(joints[index + 1])).origin.translation());
                for (std::size_t k = index + 1; k < joints.size(); ++k)
                {
                    if (k > index + 1)
                        d += model.joint(static_cast<std::size_t>(joints[k])).origin.translation().norm();
                    d += travel(joints[k]);
                }
                return d + sphere.center.norm() + sphere.radius;
            };
            double m = 1.0;
            switch (joint.type)
            {
                case JointType::Fixed:
                    return;
                case JointType::Revolute:
                case JointType::Continuous:
                {
                    const int variable = driver(j, m);
                    add(variable, std::abs(m) * axisDistance(), axisSlot(j), std::abs(m));
                    return;
                }
                case JointType::Prismatic:
                    add(driver(j, m), std::abs(m));
                    return;
                case JointType::Planar:
                    add(joint.firstVariable, 1.0);
                    add(joint.firstVariable + 1, 1.0);
                    add(joint.firstVariable + 2, axisDistance(), axisSlot(j));
                    return;
                case JointType::Floating:
                    for (int v = 0; v < joint.variableCount; ++v)
                        add(joint.firstVariable + v, kInfinity);
                    return;
            }
        };

        // Every tree's terms over its whole path, root first; how many of them come from each joint.
        std::vector<std::vector<int>> termsPerJoint(trees_.size());
        treeTerms_.assign(trees_.size(), {0, 0});
        std::vector<char> needed(trees_.size(), 0);
        for (const WorldEntry& e : world_)
            needed[static_cast<std::size_t>(e.tree)] = 1;
        for (const SelfEntry& e : self_)
            needed[static_cast<std::size_t>(e.treeA)] = needed[static_cast<std::size_t>(e.treeB)] = 1;
        std::vector<std::vector<int>> paths(trees_.size());
        for (std::size_t t = 0; t < trees_.size(); ++t)
        {
            if (!needed[t])
                continue;
            paths[t] = path(trees_[t].link);
            treeTerms_[t].first = static_cast<int>(terms_.size());
            for (std::size_t i = 0; i < paths[t].size(); ++i)
            {
                const std::size_t before = terms_.size();
                contribute(paths[t], i, trees_[t].link, trees_[t].bound);
                termsPerJoint[t].push_back(static_cast<int>(terms_.size() - before));
            }
            treeTerms_[t].second = static_cast<int>(terms_.size());
        }
        const auto sum = [&](int first, int last, double* coefficients)
        {
            for (int q = first; q < last; ++q)
                coefficients[terms_[static_cast<std::size_t>(q)].variable] +=
                    terms_[static_cast<std::size_t>(q)].global;
        };
        worldMotion_.assign(world_.size() * variables_, 0.0);
        for (std::size_t e = 0; e < world_.size(); ++e)
        {
            const auto [first, last] = treeTerms_[static_cast<std::size_t>(world_[e].tree)];
            sum(first, last, &worldMotion_[e * variables_]);
        }
        // Self pairs: the joints above both links move them together; only the others move them apart. Paths
        // from the root share a beginning, so each side's own joints are the rest of its path.
        selfMotion_.assign(self_.size() * variables_, 0.0);
        selfTerms_.assign(self_.size(), {});
        for (std::size_t p = 0; p < self_.size(); ++p)
        {
            const auto ta = static_cast<std::size_t>(self_[p].treeA), tb = static_cast<std::size_t>(self_[p].treeB);
            std::size_t shared = 0;
            while (shared < paths[ta].size() && shared < paths[tb].size() && paths[ta][shared] == paths[tb][shared])
                ++shared;
            for (const std::size_t t : {ta, tb})
            {
                int first = treeTerms_[t].first;
                for (std::size_t i = 0; i < shared; ++i)
                    first += termsPerJoint[t][i];
                const TermSpan span{static_cast<int>(t), first, treeTerms_[t].second};
                (t == ta ? selfTerms_[p].first : selfTerms_[p].second) = span;
                sum(span.begin, span.end, &selfMotion_[p * variables_]);
            }
        }
    }
}  // namespace ompl_mgs
