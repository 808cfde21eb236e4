#pragma once
// The plan view (docs/viewer.md): one self-contained HTML page, three.js inline, with the scene's obstacles,
// the robot's collision shapes at the start, the goal and along the path (slider, play), and the search
// layers of the planner's run. mgs_plan --view and mgs_benchmark --view write it; scripts/plan_figure.py
// draws the same data as a PNG.
//
//   PlanViewData view = makePlanView(context, planner, {status, exact, &path});   // after solve()
//   writePlanViewPage("plan.html", view);

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/scene/ProblemContext.h>
#include <ompl_mgs/view/PlanViewData.h>

#include <string>

namespace ompl_mgs
{
    struct PlanViewOptions
    {
        /// The link the search layers and the path trace follow; "" = the group's tip.
        std::string endEffectorLink;
        /// Path frames: the robot moves at most this joint-space distance between two (radians, and
        /// metres for a mobile base), unless the path needs more than maxFrames.
        double frameStep{0.035};
        std::size_t maxFrames{1500};
    };

    /// What the planner returned.
    struct PlanResultView
    {
        std::string status;  ///< in words
        bool exact{false};   ///< an exact solution
        /// The path as the user gets it (shortcut or not); null when there is none.
        const ompl::geometric::PathGeometric* path{nullptr};
    };

    /// The view of a planner's last run on context's query: the path, PlannerData and the planner's own
    /// accessors (no second run). @throws InputError for an unknown end-effector link
    PlanViewData makePlanView(const ProblemContext& context, const ompl::base::Planner& planner,
                              const PlanResultView& result,
                              const PlanViewOptions& options = PlanViewOptions());

    /// The view of a plan saved by mgs_plan --json (no search layers: the file has none). The file's
    /// joint_names must be the group's variables (any order). @throws InputError naming the file and field
    PlanViewData makeSavedPlanView(const ProblemContext& context, const std::string& planJsonFile,
                                   const PlanViewOptions& options = PlanViewOptions());

    /// The page: the HTML template with three.js, the viewer script and the data inline.
    std::string planViewHtml(const PlanViewData& view);
    /// Writes planViewHtml(view) to file. @throws InputError when the file cannot be written
    void writePlanViewPage(const std::string& file, const PlanViewData& view);
}  // namespace ompl_mgs
