#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/util/String.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/benchmark/BenchmarkSession.h>
#include <ompl_mgs/benchmark/BenchmarkViews.h>
#include <ompl_mgs/benchmark/ExperimentRunner.h>
#include <ompl_mgs/path/GroupJointLimits.h>
#include <ompl_mgs/benchmark/LogStore.h>
#include <ompl_mgs/benchmark/ProgressReporter.h>
#include <ompl_mgs/benchmark/QueryPerturbation.h>
#include <ompl_mgs/setup/RobotPlannerSetup.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>
#include <ompl_mgs/view/SearchLayers.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;

namespace ompl_mgs
{
    namespace
    {
        /// A query's context, and the projections its space had before applySegmentFactor set it up again:
        /// OMPL 1.5 keeps the old projections' parameters in the space's parameter set, so they must outlive
        /// the space (members are destroyed in reverse order: the context first).
        struct LoadedContext
        {
            std::vector<ompl::base::ProjectionEvaluatorPtr> replacedProjections;
            std::shared_ptr<ProblemContext> context;
            /// The same query with the real obstacles, for the fine re-check (only with padding).
            std::shared_ptr<ProblemContext> unpadded;

            void reset()
            {
                unpadded.reset();
                context.reset();  // the spaces first, then the projections they may refer to
                replacedProjections.clear();
            }
        };

        /// Same motion-check density in `factor` times longer segments (see BenchmarkConfig).
        void applySegmentFactor(const ProblemContext& context, unsigned int factor,
                                std::vector<ompl::base::ProjectionEvaluatorPtr>& replacedProjections)
        {
            if (factor <= 1)
                return;
            ompl::base::StateSpace& space = *context.si->getStateSpace();
            for (const auto& entry : space.getRegisteredProjections())
                replacedProjections.push_back(entry.second);
            const double segment = space.getLongestValidSegmentLength() * factor;
            space.setLongestValidSegmentFraction(std::min(1.0, segment / space.getMaximumExtent()));
            space.setValidSegmentCountFactor(space.getValidSegmentCountFactor() * factor);
            space.setup();  // recomputes the segment length from the fraction
        }
    }  // namespace

    BenchmarkSession::BenchmarkSession(BenchmarkConfig config, SessionOptions options,
                                       PlannerRegistry registry, ProblemContext::PoseGoalFactory poseGoals)
        : config_(std::move(config)),
          options_(std::move(options)),
          registry_(std::move(registry)),
          poseGoals_(std::move(poseGoals))
    {
        if (options_.timeLimit)
        {
            if (!(*options_.timeLimit > 0.0))
                throw InputError("--time", "must be positive");
            config_.timeLimit = *options_.timeLimit;
        }
        if (options_.runs)
        {
            if (*options_.runs == 0)
                throw InputError("--runs", "must be at least 1");
            config_.runs = *options_.runs;
        }
        if (!options_.planners.empty())
        {
            std::vector<PlannerSpec> kept;
            for (const std::string& label : options_.planners)
            {
                auto found = std::find_if(config_.planners.begin(), config_.planners.end(),
                                          [&](const PlannerSpec& p) { return p.label == label; });
                if (found == config_.planners.end())
                {
                    std::string known;
                    for (const PlannerSpec& p : config_.planners)
                        known += (known.empty() ? "" : ", ") + p.label;
                    throw InputError("--planners", "'" + label + "' is not a planner of " + config_.file +
                                                       " (labels: " + known + ")");
                }
                if (std::none_of(kept.begin(), kept.end(),
                                 [&](const PlannerSpec& p) { return p.label == label; }))
                    kept.push_back(*found);
            }
            config_.planners = kept;
        }
        for (std::size_t i = 0; i < config_.planners.size(); ++i)
            if (!registry_.contains(config_.planners[i].name))
            {
                std::string known;
                for (const std::string& n : registry_.names())
                    known += (known.empty() ? "" : ", ") + n;
                throw InputError(config_.file + ": planners[" + std::to_string(i) + "].name",
                                 "unknown planner '" + config_.planners[i].name + "' (known: " + known + ")");
            }
        output_ = options_.output.empty() ? config_.output
                                          : fs::absolute(options_.output).lexically_normal().string();
        if (output_.empty())
            throw InputError(config_.file + ": output", "missing: give an output folder here or with --out");

        std::vector<QuerySpec> base =
            firstQueriesPerScenario(listQueries(config_), options_.problemsPerScenario);
        // Read every scene and request now: a broken file fails the benchmark before hours of runs, not
        // after.
        for (const QuerySpec& q : base)
        {
            readPlanningScene(q.scene);
            readMotionPlanRequest(q.request);
        }
        queries_ = options_.shard.select(withPerturbedCopies(base, config_.perturbation.count));
        for (const std::string& view : options_.views)
            if (std::none_of(queries_.begin(), queries_.end(),
                             [&](const QuerySpec& q) { return q.experimentName() == view; }))
                throw InputError("--view",
                                 "'" + view + "' is not a query of this run (names like " +
                                     (queries_.empty() ? "shelf_0001" : queries_.front().experimentName()) +
                                     ")");
    }

    ompl::base::PlannerPtr BenchmarkSession::makePlanner(const PlannerSpec& spec,
                                                         const ompl::base::SpaceInformationPtr& si,
                                                         const ProblemContext* context) const
    {
        ompl::base::PlannerPtr planner = registry_.create(spec.name, si);
        if (context != nullptr)
        {
            RobotPlannerOptions options;
            options.endEffectorLink = config_.robot.endEffector;
            configurePlannerForRobot(*planner, *context, options);
        }
        std::vector<std::string> settings;
        for (const auto& [key, value] : spec.params)
            settings.push_back(key + "=" + value);
        std::size_t index = 0;
        while (config_.planners[index].label != spec.label)
            ++index;
        applyPlannerParams(*planner, settings,
                           config_.file + ": planners[" + std::to_string(index) + "].params");
        return planner;
    }

    SessionSummary BenchmarkSession::run(std::ostream& progress, bool terminal)
    {
        SessionSummary summary;
        summary.queries = static_cast<unsigned int>(queries_.size());
        summary.outputFolder = output_;
        const LogStore store(output_);
        store.removeTemporaries();

        PackageResolver packages;
        for (const auto& [name, dir] : config_.robot.packages)
            packages.addPackage(name, dir);
        // The robot is read once; scenes and requests per query.
        const std::shared_ptr<const RobotModel> robot =
            RobotModel::load(config_.robot.urdf, config_.robot.srdf, packages);

        ProgressReporter reporter(progress, summary.queries, terminal);
        // Perturbed copies follow their query: keep the query's context for them.
        LoadedContext loaded;
        // Our planners also get what the robot and scene make possible (end-effector heuristic, workspace
        // roots for MGS), from the context of the query being run.
        bool viewed = false;  // the query being run writes plan views (SessionOptions::views)
        const PlannerFactory factory =
            [this, &loaded, &viewed](const PlannerSpec& spec, const ompl::base::SpaceInformationPtr& si)
        {
            ompl::base::PlannerPtr planner = makePlanner(spec, si, loaded.context.get());
            if (viewed)
                prepareForView(*planner);
            return planner;
        };
        std::string contextOf;
        for (const QuerySpec& query : queries_)
        {
            const std::string name = query.experimentName();
            viewed = std::find(options_.views.begin(), options_.views.end(), name) != options_.views.end();
            if (options_.resume && store.has(name) && !viewed)
            {
                ++summary.skipped;
                reporter.queryDone(name, 0.0, true);
                continue;
            }
            const auto started = std::chrono::steady_clock::now();
            if (!loaded.context || contextOf != query.baseName())
            {
                loaded.reset();
                const PlanningScene scene = readPlanningScene(query.scene);
                const MotionPlanRequest request = readMotionPlanRequest(query.request);
                const auto build = [&](double padding)
                {
                    auto context = ProblemContext::build(robot, scene, query.scene, request, query.request,
                                                         config_.robot.group, packages,
                                                         ProblemFiles().motionResolution, padding);
                    applySegmentFactor(*context, config_.validSegmentCountFactor, loaded.replacedProjections);
                    return context;
                };
                loaded.context = build(config_.padding);
                if (config_.padding > 0.0)
                    loaded.unpadded = build(0.0);
                contextOf = query.baseName();
            }
            const ProblemContext* context = loaded.context.get();
            ompl::base::ProblemDefinitionPtr problem = context->makeProblemDefinition(poseGoals_);
            if (query.perturbation > 0)
            {
                problem =
                    perturbedProblem(problem, config_.perturbation, query.baseName(), query.perturbation);
                if (!problem)
                {
                    ++summary.invalidPerturbations;
                    reporter.queryDone(name + " (no valid perturbation)", 0.0, false);
                    continue;
                }
            }

            ExperimentSpec spec;
            spec.name = name;
            spec.parameters = {{"scenario", "TEXT", query.scenario},
                               {"query_id", "TEXT", query.id},
                               {"base_query", "TEXT", query.baseName()},
                               {"perturbation", "INTEGER", std::to_string(query.perturbation)},
                               {"cost_dt", "REAL", ompl::toString(config_.timing.dt)},
                               {"valid_segment_count_factor", "INTEGER",
                                std::to_string(context->si->getStateSpace()->getValidSegmentCountFactor())},
                               {"padding", "REAL", ompl::toString(config_.padding)}};
            spec.si = context->si;
            spec.problem = problem;
            spec.planners = config_.planners;
            spec.timeLimit = config_.timeLimit;
            spec.runs = config_.runs;
            spec.maxMemoryMb = config_.maxMemoryMb;
            spec.simplify = config_.simplify;
            spec.simplifierSeedName = query.baseName();
            spec.measurement.limits =
                groupJointLimits(*robot, context->group, *context->space, config_.timing, config_.file);
            spec.measurement.dt = config_.timing.dt;
            if (loaded.unpadded)
                spec.measurement.recheckSpace = loaded.unpadded->si;
            const bool jointGoal = std::dynamic_pointer_cast<ompl::base::GoalState>(problem->getGoal()) ||
                                   std::dynamic_pointer_cast<ompl::base::GoalStates>(problem->getGoal());
            if (!jointGoal)
                spec.freshGoal = [context, this]()
                {
                    return context->makeProblemDefinition(poseGoals_)->getGoal();
                };
            if (viewed)
                spec.afterRun = planViewWriter(loaded.context, (fs::path(output_) / "views" / name).string(),
                                               config_.robot.endEffector);
            runExperiment(spec, factory, store.temporaryPath(name));
            store.commit(name);
            ++summary.ran;
            reporter.queryDone(
                name, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                false);
        }
        reporter.finish();

        if (options_.statistics)
        {
            const std::vector<std::string> logs = store.logs();
            if (logs.empty())
                return summary;
            const std::string database = (fs::path(output_) / "results.db").string();
            summary.statisticsStatus =
                makeStatisticsDatabase(logs, database, true, (fs::path(output_) / "statistics.log").string(),
                                       options_.statisticsTool);
            if (summary.statisticsStatus == 0)
            {
                summary.database = database;
                const std::string pdf = (fs::path(output_) / "results.pdf").string();
                if (fs::exists(pdf))
                    summary.plots = pdf;
            }
        }
        return summary;
    }
}  // namespace ompl_mgs
