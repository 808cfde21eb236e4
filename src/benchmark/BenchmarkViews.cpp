#include <ompl/geometric/PathGeometric.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/BenchmarkViews.h>
#include <ompl_mgs/view/PlanView.h>

#include <filesystem>
#include <set>

namespace ompl_mgs
{
    std::function<void(const ompl::base::Planner&, const ompl::base::ProblemDefinition&)> planViewWriter(
        std::shared_ptr<const ProblemContext> context, const std::string& folder,
        const std::string& endEffectorLink)
    {
        std::error_code error;
        std::filesystem::create_directories(folder, error);
        if (error)
            throw InputError(folder, "cannot create the folder of the plan views: " + error.message());
        auto written = std::make_shared<std::set<std::string>>();
        return [context, folder, endEffectorLink, written](const ompl::base::Planner& planner,
                                                           const ompl::base::ProblemDefinition& problem)
        {
            if (!written->insert(planner.getName()).second)
                return;  // later runs of a planner: its first one is on the page
            const auto path =
                std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(problem.getSolutionPath());
            PlanResultView result;
            result.exact = problem.hasExactSolution();
            result.status = result.exact                       ? "Exact solution"
                            : problem.hasApproximateSolution() ? "Approximate solution"
                                                               : "no solution within the run's limits";
            result.path = path.get();
            PlanViewOptions options;
            options.endEffectorLink = endEffectorLink;
            writePlanViewPage(folder + "/" + planner.getName() + ".html",
                              makePlanView(*context, planner, result, options));
        };
    }
}  // namespace ompl_mgs
