#pragma once
// Conservative sphere covers of collision bodies, computed once from the body's primitive or mesh.
//
// A cover has two levels under one bounding sphere: a few coarse spheres, and under each coarse sphere a few
// fine ones that cover the same part of the body more tightly. "Cover" means what FCL tests: every point of
// a primitive's solid, every point of a mesh's triangles (FCL treats meshes as surfaces). So a cover sphere
// that does not touch an obstacle proves that its part of the body does not either.
//
// Each sphere also carries an inner radius: the ball of that radius about the same centre lies inside the
// body (a primitive's solid, or the volume a closed mesh encloses). Inner balls prove contact (see
// CoverChecker); 0 means none (open meshes, centres outside).
//
// How they are made: the body is cut into small convex pieces (sub-triangles of a mesh, cells of a box or a
// cylinder; a piece lies in a sphere when its corners do) and candidate centres are laid on a grid through
// the body. A greedy set cover picks centres; the tolerance (how far a sphere may reach past the body) is
// the smallest for which at most the requested number of spheres suffice. Spheres and capsules have exact
// closed-form covers (centres on the axis).

#include <fcl/geometry/collision_geometry.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ompl_mgs
{
    struct CoverSphere
    {
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        double radius{0.0};       ///< the part of the body assigned to this sphere lies within it
        double innerRadius{0.0};  ///< the ball of this radius about center lies inside the body
    };

    struct BodyCover
    {
        /// What FCL collides and what inner balls mean.
        enum class Interior
        {
            Solid,          ///< a primitive (FCL: the solid); inner balls lie in the solid
            ClosedSurface,  ///< a closed, consistently oriented mesh; inner balls lie in its volume
            OpenSurface     ///< any other mesh or shape: no inner balls
        };
        Interior interior{Interior::OpenSurface};
        CoverSphere bound;                ///< contains the whole body
        std::vector<CoverSphere> coarse;  ///< together they contain the whole body
        std::vector<CoverSphere> fine;    ///< children of coarse[i]: fine[fineBegin[i] .. fineBegin[i + 1])
        std::vector<int> fineBegin;       ///< coarse.size() + 1 entries
        /// Upper bounds on how far a point of a coarse (fine) sphere can be from the body.
        double coarseOvershoot{0.0}, fineOvershoot{0.0};
        double volume{0.0};  ///< of a solid or of a closed mesh's volume; 0 otherwise
        /// Points of the body's surface (meshes: up to 32 vertices in farthest-point order; primitives:
        /// points spread over the surface) and whether the surface is one piece (meshes: edge-connected
        /// triangles). Contact proofs use them: a surface point deep inside another body.
        std::vector<Eigen::Vector3d> surfacePoints;
        bool connectedSurface{false};
        /// An oriented box holding the whole body (rotation, centre, half sides), when one is worth it: the
        /// last test before FCL (exact for boxes, tight for box-like meshes). Spheres have none.
        bool hasBox{false};
        Eigen::Matrix3d boxRotation{Eigen::Matrix3d::Identity()};
        Eigen::Vector3d boxCenter{Eigen::Vector3d::Zero()}, boxHalf{Eigen::Vector3d::Zero()};
        std::string method;  ///< e.g. "capsule chain", "box cells", "mesh sub-triangles"
    };

    struct CoverSettings
    {
        int coarseSpheres{8};  ///< at most this many coarse spheres per body
        int finePerCoarse{8};  ///< at most this many fine spheres under each coarse one
        int candidates{260};   ///< about this many candidate centres
        int pieces{900};       ///< about this many pieces the body is cut into
    };

    /// The cover of a geometry in its own frame. Primitives (box, sphere, cylinder, capsule, cone) and
    /// fcl::BVHModel<OBBRSS> meshes; any other shape gets its bounding sphere as its only sphere.
    BodyCover computeBodyCover(const fcl::CollisionGeometryd& geometry, const CoverSettings& settings = {});

    /// Volumes of a cover measured on a grid of samples (for reports; slow).
    struct CoverVolume
    {
        double body{0.0};           ///< m^3 of the body (analytic for primitives, enclosed for closed meshes)
        double coverOutside{0.0};   ///< m^3 of the cover's union outside the body
        double bodyUncovered{0.0};  ///< m^3 of the body outside the cover (0 for solids, by construction)
        /// coverOutside / body, the cover's volume excess.
        double excess() const { return body > 0.0 ? coverOutside / body : 0.0; }
    };
    /// fine: measure the fine level (else the coarse one). samplesPerAxis: grid samples along each axis.
    CoverVolume measureCoverVolume(const BodyCover& cover, const fcl::CollisionGeometryd& geometry, bool fine,
                                   int samplesPerAxis = 60);
}  // namespace ompl_mgs
