#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_mgs/benchmark/ExperimentRunner.h>
#include <ompl_mgs/benchmark/SolutionSimplification.h>
#include <ompl_mgs/path/SeededPathSimplifier.h>

#include <sstream>
#include <stdexcept>

namespace ompl_mgs
{
    std::string runExperiment(const ExperimentSpec& spec, const PlannerFactory& factory)
    {
        ompl::geometric::SimpleSetup setup(spec.si);
        // Copied into SimpleSetup's own problem definition: replacing that object leaves OMPL 1.5's
        // SimpleSetup in a half-configured state (its path simplifier, for one, is never made).
        const ompl::base::ProblemDefinitionPtr& pdef = setup.getProblemDefinition();
        for (unsigned int i = 0; i < spec.problem->getStartStateCount(); ++i)
            pdef->addStartState(spec.problem->getStartState(i));
        setup.setGoal(spec.problem->getGoal());
        if (spec.problem->hasOptimizationObjective())
            setup.setOptimizationObjective(spec.problem->getOptimizationObjective());

        std::vector<ompl::base::PlannerPtr> planners;
        for (const PlannerSpec& p : spec.planners)
        {
            ompl::base::PlannerPtr planner = factory(p, spec.si);
            planner->setName(p.label);
            planners.push_back(planner);
        }
        // SimpleSetup::setup (called by Benchmark) would otherwise allocate a default planner of its own.
        if (!planners.empty())
            setup.setPlanner(planners.front());

        ompl::tools::Benchmark benchmark(setup, spec.name);
        for (const auto& [name, type, value] : spec.parameters)
            benchmark.addExperimentParameter(name, type, value);
        for (const ompl::base::PlannerPtr& planner : planners)
            benchmark.addPlanner(planner);
        // Every run shortcuts with the same random draws (seeded by the query, not the run) and no random
        // repair: repeated runs of a deterministic planner give the same path, and planners differ only by
        // the paths they found. Done here rather than by Benchmark (SolutionSimplification.h says why).
        const std::uint32_t seed =
            simplifierSeed(spec.simplifierSeedName.empty() ? spec.name : spec.simplifierSeedName);
        const PathMeasurement measurement = spec.measurement;
        const bool simplify = spec.simplify;
        benchmark.setPostRunEvent(
            [&setup, &spec, measurement, simplify, seed](const ompl::base::PlannerPtr& planner,
                                                         ompl::tools::Benchmark::RunProperties& run)
            {
                if (simplify)
                {
                    SeededPathSimplifier simplifier(setup.getSpaceInformation(), setup.getGoal(), seed);
                    simplifySolutionOfRun(setup, simplifier, run);
                }
                addPathProperties(setup, measurement, run);
                if (spec.afterRun)
                    spec.afterRun(*planner, *setup.getProblemDefinition());
            });
        if (spec.freshGoal)
            benchmark.setPreRunEvent([&setup, &spec](const ompl::base::PlannerPtr&)
                                     { setup.setGoal(spec.freshGoal()); });

        ompl::tools::Benchmark::Request request(spec.timeLimit, spec.maxMemoryMb, spec.runs);
        request.displayProgress = false;    // mgs_benchmark reports progress per query itself
        request.saveConsoleOutput = false;  // no console files in the working directory
        request.simplify = false;           // the post-run event simplifies
        benchmark.benchmark(request);
        // To text, not saveResultsToFile: that one does not report a failed write, and when it cannot open
        // the file it writes ompl_<host>_<date>.log into the working folder instead (LogStore writes).
        std::ostringstream log;
        if (!benchmark.saveResultsToStream(log) || !log)
            throw std::runtime_error("OMPL produced no benchmark log for " + spec.name);
        return log.str();
    }
}  // namespace ompl_mgs
