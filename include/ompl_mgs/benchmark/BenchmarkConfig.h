#pragma once
// The benchmark configuration (one YAML file; relative paths are relative to it). See docs/benchmark.md for
// the format. Reading it checks every field and throws InputError("FILE: field", problem) on the first fault.

#include <ompl_mgs/path/TimingSpec.h>
#include <ompl_mgs/scene/ValidityOptions.h>
#include <ompl_mgs/setup/SegmentFactor.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    struct RobotSpec
    {
        std::string urdf;
        std::string srdf;                                           ///< "" when not given
        std::vector<std::pair<std::string, std::string>> packages;  ///< NAME -> DIR, in file order
        std::string group;
        std::string endEffector;  ///< "" when not given
    };

    /// One scene + request pair.
    struct QueryFiles
    {
        std::string scene;
        std::string request;
    };

    /// A named set of queries (a scenario): a MotionBenchMaker folder or an explicit list.
    struct ProblemSetSpec
    {
        std::string name;
        std::string folder;               ///< "" for an explicit list
        std::vector<QueryFiles> queries;  ///< the explicit list (empty for a folder)
    };

    struct PlannerSpec
    {
        std::string name;   ///< registry name
        std::string label;  ///< unique name in the logs (defaults to name)
        std::vector<std::pair<std::string, std::string>> params;  ///< KEY -> VALUE, in file order
    };

    /// Perturbed copies of every query: start and joint goal moved by uniform noise in [-size, size] per
    /// joint.
    struct PerturbationSpec
    {
        unsigned int count{0};
        double size{0.0};
        std::uint64_t seed{1};
        unsigned int attempts{100};  ///< draws per copy before giving it up
    };

    struct BenchmarkConfig
    {
        std::string file;  ///< the configuration file, for messages
        RobotSpec robot;
        std::vector<ProblemSetSpec> problemSets;
        std::vector<PlannerSpec> planners;
        double timeLimit{5.0};
        unsigned int runs{5};
        double maxMemoryMb{4096.0};
        bool simplify{true};
        std::uint64_t seed{0};  ///< OMPL's global seed for the sampling planners; 0 leaves OMPL's own
        /// Motions are checked in K times longer segments of K sub-steps each: the same states are checked,
        /// but planners that scale a distance with the segment length (BiTRRT connects trees only closer
        /// than 10 segments) see OMPL-like segments. 1 leaves the problem's setting; the default is
        /// mgs_plan's (SegmentFactor.h).
        unsigned int validSegmentCountFactor{DEFAULT_VALID_SEGMENT_COUNT_FACTOR};
        /// Metres the links the group moves grow by against the world while planning (ProblemFiles::padding);
        /// the fine re-check of the paths uses an unpadded context of the same query. 0 = none.
        double padding{0.0};
        /// How states and motions are checked (state_check: covers|fcl, motion_check: certified|sampled;
        /// ProblemFiles::validity, docs/scene.md "Checking modes"), planning and re-check alike.
        ValidityOptions validity{};
        PerturbationSpec perturbation;
        TimingSpec timing;
        std::string output;  ///< output folder ("" when not given)
    };

    /// Reads and checks a configuration file. @throws InputError
    BenchmarkConfig loadBenchmarkConfig(const std::string& path);

    /// Parses configuration text; file names it in messages and relative paths are resolved against baseDir.
    /// Existence of files is checked here too. @throws InputError
    BenchmarkConfig parseBenchmarkConfig(const std::string& text, const std::string& file,
                                         const std::string& baseDir);
}  // namespace ompl_mgs
