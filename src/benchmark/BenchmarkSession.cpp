#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/util/String.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/InputLimits.h>
#include <ompl_mgs/benchmark/BenchmarkLog.h>
#include <ompl_mgs/benchmark/BenchmarkSession.h>
#include <ompl_mgs/benchmark/BenchmarkViews.h>
#include <ompl_mgs/benchmark/ExperimentRunner.h>
#include <ompl_mgs/benchmark/ProgressReporter.h>
#include <ompl_mgs/benchmark/QueryPerturbation.h>
#include <ompl_mgs/path/GroupJointLimits.h>
#include <ompl_mgs/scene/RequestYaml.h>
#include <ompl_mgs/scene/SceneYaml.h>
#include <ompl_mgs/setup/OmplPlannerSetup.h>
#include <ompl_mgs/view/SearchLayers.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;

namespace ompl_mgs
{
    namespace
    {
        /// A query's contexts and the projections their spaces had before the segment factor set them up
        /// again (OmplPlannerSetup.h: they must outlive the spaces; members are destroyed in reverse order).
        struct LoadedContext
        {
            ReplacedProjections replacedProjections;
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

        std::string joined(const std::vector<std::string>& items)
        {
            std::string out;
            for (const std::string& item : items)
                out += (out.empty() ? "" : ", ") + item;
            return out;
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
            config_.timeLimit = checkedPlanningTime(*options_.timeLimit, "--time");
        if (options_.runs)
        {
            if (*options_.runs == 0)
                throw InputError("--runs", "must be at least 1");
            config_.runs = *options_.runs;
        }
        if (options_.problemsPerScenario && *options_.problemsPerScenario == 0)
            throw InputError("--problems", "must be at least 1 (leave it out to run every query)");
        if (options_.statisticsTimeLimit &&
            !(*options_.statisticsTimeLimit > 0.0 && std::isfinite(*options_.statisticsTimeLimit)))
            throw InputError("--statistics-time-limit", "must be a positive number of seconds");
        if (options_.planners)
        {
            if (options_.planners->empty())
                throw InputError("--planners", "no planner label given");
            std::vector<PlannerSpec> kept;
            for (const std::string& label : *options_.planners)
            {
                auto found = std::find_if(config_.planners.begin(), config_.planners.end(),
                                          [&](const PlannerSpec& p) { return p.label == label; });
                if (found == config_.planners.end())
                {
                    std::vector<std::string> known;
                    for (const PlannerSpec& p : config_.planners)
                        known.push_back(p.label);
                    throw InputError("--planners", "'" + label + "' is not a planner of " + config_.file +
                                                       " (labels: " + joined(known) + ")");
                }
                if (std::none_of(kept.begin(), kept.end(),
                                 [&](const PlannerSpec& p) { return p.label == label; }))
                    kept.push_back(*found);
            }
            config_.planners = kept;
        }
        for (std::size_t i = 0; i < config_.planners.size(); ++i)
            if (!registry_.contains(config_.planners[i].name))
                throw InputError(config_.file + ": planners[" + std::to_string(i) + "].name",
                                 "unknown planner '" + config_.planners[i].name +
                                     "' (known: " + joined(registry_.names()) + ")");
        if (options_.output && options_.output->empty())
            throw InputError("--out", "empty folder name");
        output_ =
            options_.output ? fs::absolute(*options_.output).lexically_normal().string() : config_.output;
        if (output_.empty())
            throw InputError(config_.file + ": output", "missing: give an output folder here or with --out");

        std::vector<QuerySpec> base =
            firstQueriesPerScenario(listQueries(config_), options_.problemsPerScenario.value_or(0));
        queries_ = options_.shard.select(withPerturbedCopies(base, config_.perturbation.count));
        for (const std::string& view : options_.views)
            if (std::none_of(queries_.begin(), queries_.end(),
                             [&](const QuerySpec& q) { return q.experimentName() == view; }))
                throw InputError("--view",
                                 "'" + view + "' is not a query of this run (names like " +
                                     (queries_.empty() ? "shelf_0001" : queries_.front().experimentName()) +
                                     ")");

        for (const auto& [name, dir] : config_.robot.packages)
            packages_.addPackage(name, dir);
        robot_ = RobotModel::load(config_.robot.urdf, config_.robot.srdf, packages_);
        if (!robot_->hasGroup(config_.robot.group))
            throw InputError(config_.file + ": robot.group",
                             "unknown group '" + config_.robot.group + "' of robot '" + robot_->name() +
                                 "' (groups: " + joined(robot_->groupNames()) + ")");
        if (!config_.robot.endEffector.empty() && robot_->linkIndex(config_.robot.endEffector) < 0)
            throw InputError(
                config_.file + ": robot.end_effector",
                "unknown link '" + config_.robot.endEffector + "' of robot '" + robot_->name() + "'");
        // A broken query or planner parameter fails the benchmark before hours of runs, not after.
        checkQueriesAndPlanners(base);

        store_ = std::make_unique<LogStore>(output_);
        store_->removeTemporaries();  // after the lock: they are no other run's
    }

    BenchmarkSession::~BenchmarkSession() = default;

    std::shared_ptr<ProblemContext> BenchmarkSession::buildContext(const QuerySpec& query,
                                                                   double padding) const
    {
        return ProblemContext::build(robot_, readPlanningScene(query.scene), query.scene,
                                     readMotionPlanRequest(query.request), query.request, config_.robot.group,
                                     packages_, ProblemFiles().motionResolution, padding, config_.validity);
    }

    void BenchmarkSession::checkQueriesAndPlanners(const std::vector<QuerySpec>& base) const
    {
        std::shared_ptr<ProblemContext> first;
        for (const QuerySpec& q : base)
        {
            std::shared_ptr<ProblemContext> context = buildContext(q, config_.padding);
            context->makeProblemDefinition(poseGoals_);
            if (!first)
                first = std::move(context);
        }
        if (!first)
            return;
        for (const PlannerSpec& spec : config_.planners)
            makePlanner(spec, first->si, first.get());
    }

    ompl::base::PlannerPtr BenchmarkSession::makePlanner(const PlannerSpec& spec,
                                                         const ompl::base::SpaceInformationPtr& si,
                                                         const ProblemContext* context) const
    {
        std::size_t index = 0;
        while (config_.planners[index].label != spec.label)
            ++index;
        const std::string field = config_.file + ": planners[" + std::to_string(index) + "].params.";
        RobotPlannerOptions options;
        options.endEffectorLink = config_.robot.endEffector;
        return makeRobotPlanner(registry_, spec.name, si, context, options, spec.params,
                                [&field](const std::string& key, const std::string&) { return field + key; });
    }

    SessionSummary BenchmarkSession::run(std::ostream& progress, bool terminal)
    {
        SessionSummary summary;
        summary.queries = static_cast<unsigned int>(queries_.size());
        summary.outputFolder = output_;
        const LogStore& store = *store_;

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
            if (options_.resume && !viewed)
            {
                const std::string problem = store.problem(name);
                if (problem.empty())
                {
                    ++summary.skipped;
                    reporter.queryDone(name, 0.0, true);
                    continue;
                }
                if (problem != "missing")
                {
                    // A log cut short (a full disk, a crash of an older version): run the query again, keep
                    // what the log held.
                    const std::string aside = store.setAside(store.logPath(name));
                    summary.rerunLogs.emplace_back(aside, problem);
                    reporter.note(name + ": its log is not complete (" + problem + "); moved to " + aside +
                                  ", running the query again");
                }
            }
            const auto started = std::chrono::steady_clock::now();
            if (!loaded.context || contextOf != query.baseName())
            {
                loaded.reset();
                const auto build = [&](double padding)
                {
                    std::shared_ptr<ProblemContext> context = buildContext(query, padding);
                    applyValidSegmentCountFactor(*context, config_.validSegmentCountFactor,
                                                 loaded.replacedProjections,
                                                 config_.file + ": valid_segment_count_factor");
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
                groupJointLimits(*robot_, context->group, *context->space, config_.timing, config_.file);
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
            store.write(name, runExperiment(spec, factory));
            ++summary.ran;
            reporter.queryDone(
                name, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                false);
        }
        reporter.finish();

        if (!options_.statistics)
            return summary;
        // Every log in the folder goes into the database, also those copied in from other shards: one that is
        // not complete would make the script read for ever, so it is set aside and left out.
        std::vector<std::string> logs;
        for (const std::string& log : store.logs())
        {
            const std::string problem = benchmarkLogFileProblem(log);
            if (problem.empty())
                logs.push_back(log);
            else
            {
                const std::string aside = store.setAside(log);
                summary.excludedLogs.emplace_back(aside, problem);
                progress << "mgs_benchmark: " << log << " is not complete (" << problem << "); moved to "
                         << aside << " and left out of the database" << std::endl;
            }
        }
        if (logs.empty())
            return summary;
        const std::string database = (fs::path(output_) / "results.db").string();
        summary.statisticsRan = true;
        summary.statisticsTimeLimit =
            options_.statisticsTimeLimit.value_or(defaultStatisticsTimeLimit(logs.size()));
        summary.statistics =
            makeStatisticsDatabase(logs, database, true, (fs::path(output_) / "statistics.log").string(),
                                   summary.statisticsTimeLimit, options_.statisticsTool);
        if (summary.statistics.succeeded())
        {
            summary.database = database;
            const std::string pdf = (fs::path(output_) / "results.pdf").string();
            if (fs::exists(pdf))
                summary.plots = pdf;
        }
        return summary;
    }
}  // namespace ompl_mgs
