#include <ompl_mgs/InputError.h>
#include <ompl_mgs/InputFile.h>
#include <ompl_mgs/InputLimits.h>
#include <ompl_mgs/YamlAliases.h>
#include <ompl_mgs/benchmark/BenchmarkConfig.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace ompl_mgs
{
    namespace
    {
        /// Field access with messages that name the file and the field path.
        class FieldReader
        {
          public:
            FieldReader(std::string file, std::string baseDir)
                : file_(std::move(file)), baseDir_(std::move(baseDir))
            {
            }

            [[noreturn]] void fail(const std::string& field, const std::string& problem,
                                   const YAML::Node& node) const
            {
                std::string where = field.empty() ? file_ : file_ + ": " + field;
                if (node.IsDefined() && node.Mark().line >= 0)
                    where += " (line " + std::to_string(node.Mark().line + 1) + ")";
                throw InputError(where, problem);
            }

            /// A mapping's key as text (a key that is itself a list or mapping is refused, not thrown as
            /// yaml-cpp's bad conversion: found by fuzz_benchmark_config).
            std::string key(const YAML::Node& keyNode, const std::string& field) const
            {
                if (!keyNode.IsScalar())
                    fail(field, "expected a plain key, got a list or mapping as key", keyNode);
                return keyNode.Scalar();
            }

            void allowOnly(const YAML::Node& map, const std::string& field,
                           const std::set<std::string>& keys) const
            {
                for (const auto& entry : map)
                {
                    const std::string key = this->key(entry.first, field);
                    if (keys.count(key) == 0)
                    {
                        std::string known;
                        for (const std::string& k : keys)
                            known += (known.empty() ? "" : ", ") + k;
                        fail(join(field, key), "unknown field (known: " + known + ")", entry.first);
                    }
                }
            }

            void requireMap(const YAML::Node& node, const std::string& field) const
            {
                if (!node.IsMap())
                    fail(field, "expected a mapping", node);
            }

            std::string string(const YAML::Node& node, const std::string& field) const
            {
                if (!node.IsScalar() || node.Scalar().empty())
                    fail(field, "expected a non-empty text", node);
                return node.Scalar();
            }

            double positive(const YAML::Node& node, const std::string& field) const
            {
                const double value = number(node, field);
                if (!(value > 0.0))
                    fail(field, "must be positive, got " + node.Scalar(), node);
                return value;
            }

            /// A number within the bounds of InputLimits.h (checkedPlanningTime, checkedPadding), with the
            /// file, field and line in the message.
            double bounded(const YAML::Node& node, const std::string& field,
                           double (*check)(double, const std::string&)) const
            {
                const double value = number(node, field);
                try
                {
                    return check(value, field);
                }
                catch (const InputError& e)
                {
                    fail(field, e.problem(), node);
                }
            }

            /// A text parsed by parse (parseStateCheck, parseMotionCheck), with the file, field and line in
            /// the message.
            template <typename T>
            T parsed(const YAML::Node& node, const std::string& field,
                     T (*parse)(const std::string&, const std::string&)) const
            {
                const std::string text = string(node, field);
                try
                {
                    return parse(text, field);
                }
                catch (const InputError& e)
                {
                    fail(field, e.problem(), node);
                }
            }

            double nonNegative(const YAML::Node& node, const std::string& field) const
            {
                const double value = number(node, field);
                if (!(value >= 0.0))
                    fail(field, "must not be negative, got " + node.Scalar(), node);
                return value;
            }

            std::uint64_t count(const YAML::Node& node, const std::string& field, std::uint64_t minimum) const
            {
                if (!node.IsScalar())
                    fail(field, "expected a whole number", node);
                const std::string& text = node.Scalar();
                if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
                    text.size() > 18)
                    fail(field, "expected a whole number, got '" + text + "'", node);
                const std::uint64_t value = std::stoull(text);
                if (value < minimum)
                    fail(field, "must be at least " + std::to_string(minimum) + ", got " + text, node);
                return value;
            }

            bool boolean(const YAML::Node& node, const std::string& field) const
            {
                bool value = false;
                if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
                    fail(field, "expected true or false", node);
                return value;
            }

            /// A path relative to the configuration file, made absolute and normalised.
            std::string path(const YAML::Node& node, const std::string& field) const
            {
                const fs::path p(string(node, field));
                return (p.is_absolute() ? p : fs::path(baseDir_) / p).lexically_normal().string();
            }

            // The error_code forms: a path the system refuses (a name too long, found by
            // fuzz_benchmark_config) is bad input, not an escaping filesystem_error.
            std::string existingFile(const YAML::Node& node, const std::string& field) const
            {
                const std::string p = path(node, field);
                std::error_code error;
                if (!fs::is_regular_file(p, error))
                    fail(field, "no such file '" + p + "'" + reason(error), node);
                return p;
            }

            std::string existingFolder(const YAML::Node& node, const std::string& field) const
            {
                const std::string p = path(node, field);
                std::error_code error;
                if (!fs::is_directory(p, error))
                    fail(field, "no such folder '" + p + "'" + reason(error), node);
                return p;
            }

            static std::string reason(const std::error_code& error)
            {
                return error && error != std::errc::no_such_file_or_directory ? " (" + error.message() + ")"
                                                                              : std::string();
            }

            static std::string join(const std::string& field, const std::string& key)
            {
                return field.empty() ? key : field + "." + key;
            }
            static std::string index(const std::string& field, std::size_t i)
            {
                return field + "[" + std::to_string(i) + "]";
            }

          private:
            double number(const YAML::Node& node, const std::string& field) const
            {
                double value = 0.0;
                if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
                    fail(field, "expected a finite number", node);
                return value;
            }

            std::string file_;
            std::string baseDir_;
        };

        /// Names end up in experiment names, log file names and the database: keep them plain.
        bool isPlainName(const std::string& name)
        {
            return !name.empty() && std::all_of(name.begin(), name.end(),
                                                [](char c) {
                                                    return std::isalnum(static_cast<unsigned char>(c)) ||
                                                           c == '_' || c == '-' || c == '+';
                                                });
        }

        RobotSpec readRobot(const FieldReader& r, const YAML::Node& node)
        {
            r.requireMap(node, "robot");
            r.allowOnly(node, "robot", {"urdf", "srdf", "packages", "group", "end_effector"});
            RobotSpec robot;
            if (!node["urdf"])
                r.fail("robot.urdf", "missing", node);
            robot.urdf = r.existingFile(node["urdf"], "robot.urdf");
            if (node["srdf"])
                robot.srdf = r.existingFile(node["srdf"], "robot.srdf");
            if (const YAML::Node packages = node["packages"])
            {
                r.requireMap(packages, "robot.packages");
                for (const auto& entry : packages)
                {
                    const std::string name = r.key(entry.first, "robot.packages");
                    robot.packages.emplace_back(name,
                                                r.existingFolder(entry.second, "robot.packages." + name));
                }
            }
            if (!node["group"])
                r.fail("robot.group", "missing", node);
            robot.group = r.string(node["group"], "robot.group");
            if (node["end_effector"])
                robot.endEffector = r.string(node["end_effector"], "robot.end_effector");
            return robot;
        }

        QueryFiles readQueryFiles(const FieldReader& r, const YAML::Node& node, const std::string& field)
        {
            r.requireMap(node, field);
            r.allowOnly(node, field, {"scene", "request"});
            if (!node["scene"])
                r.fail(field + ".scene", "missing", node);
            if (!node["request"])
                r.fail(field + ".request", "missing", node);
            return QueryFiles{r.existingFile(node["scene"], field + ".scene"),
                              r.existingFile(node["request"], field + ".request")};
        }

        ProblemSetSpec folderSet(const FieldReader& r, const YAML::Node& node, const std::string& field,
                                 std::string name)
        {
            ProblemSetSpec set;
            set.folder = r.existingFolder(node, field);
            set.name = name.empty() ? fs::path(set.folder).filename().string() : std::move(name);
            if (!isPlainName(set.name))
                r.fail(field,
                       "the folder name '" + set.name +
                           "' is not a plain name (letters, digits, _ - +): give the set a name",
                       node);
            return set;
        }

        std::vector<ProblemSetSpec> readProblems(const FieldReader& r, const YAML::Node& node)
        {
            std::vector<ProblemSetSpec> sets;
            if (node.IsScalar())
            {
                sets.push_back(folderSet(r, node, "problems", ""));
                return sets;
            }
            if (!node.IsSequence() || node.size() == 0)
                r.fail("problems", "expected a folder, a list of {scene, request} or a list of named sets",
                       node);
            ProblemSetSpec pairs;
            pairs.name = "queries";
            for (std::size_t i = 0; i < node.size(); ++i)
            {
                const std::string field = FieldReader::index("problems", i);
                const YAML::Node item = node[i];
                if (item.IsMap() && item["scene"])
                {
                    pairs.queries.push_back(readQueryFiles(r, item, field));
                    continue;
                }
                if (item.IsScalar())
                {
                    sets.push_back(folderSet(r, item, field, ""));
                    continue;
                }
                r.requireMap(item, field);
                r.allowOnly(item, field, {"name", "folder", "queries"});
                if (!item["name"])
                    r.fail(field + ".name", "missing", item);
                const std::string name = r.string(item["name"], field + ".name");
                if (!isPlainName(name))
                    r.fail(field + ".name", "'" + name + "' is not a plain name (letters, digits, _ - +)",
                           item["name"]);
                if (item["folder"] && item["queries"])
                    r.fail(field, "give either folder or queries, not both", item);
                if (item["folder"])
                {
                    sets.push_back(folderSet(r, item["folder"], field + ".folder", name));
                    continue;
                }
                if (!item["queries"] || !item["queries"].IsSequence() || item["queries"].size() == 0)
                    r.fail(field + ".queries", "expected a non-empty list of {scene, request}", item);
                ProblemSetSpec set;
                set.name = name;
                for (std::size_t k = 0; k < item["queries"].size(); ++k)
                    set.queries.push_back(
                        readQueryFiles(r, item["queries"][k], FieldReader::index(field + ".queries", k)));
                sets.push_back(std::move(set));
            }
            if (!pairs.queries.empty())
            {
                if (!sets.empty())
                    r.fail("problems",
                           "mixes {scene, request} pairs with named sets: put the pairs in a named set",
                           node);
                sets.push_back(std::move(pairs));
            }
            std::set<std::string> names;
            for (std::size_t i = 0; i < sets.size(); ++i)
                if (!names.insert(sets[i].name).second)
                    r.fail(FieldReader::index("problems", i),
                           "scenario name '" + sets[i].name + "' used twice", node[i]);
            return sets;
        }

        std::vector<PlannerSpec> readPlanners(const FieldReader& r, const YAML::Node& node)
        {
            if (!node.IsSequence() || node.size() == 0)
                r.fail("planners", "expected a non-empty list of {name, label, params}", node);
            std::vector<PlannerSpec> planners;
            std::set<std::string> labels;
            for (std::size_t i = 0; i < node.size(); ++i)
            {
                const std::string field = FieldReader::index("planners", i);
                const YAML::Node item = node[i];
                PlannerSpec planner;
                if (item.IsScalar())
                    planner.name = r.string(item, field);
                else
                {
                    r.requireMap(item, field);
                    r.allowOnly(item, field, {"name", "label", "params"});
                    if (!item["name"])
                        r.fail(field + ".name", "missing", item);
                    planner.name = r.string(item["name"], field + ".name");
                    if (item["label"])
                        planner.label = r.string(item["label"], field + ".label");
                    if (const YAML::Node params = item["params"])
                    {
                        r.requireMap(params, field + ".params");
                        for (const auto& entry : params)
                        {
                            const std::string key = r.key(entry.first, field + ".params");
                            planner.params.emplace_back(key,
                                                        r.string(entry.second, field + ".params." + key));
                        }
                    }
                }
                if (planner.label.empty())
                    planner.label = planner.name;
                if (!isPlainName(planner.label))
                    r.fail(field + ".label",
                           "'" + planner.label + "' is not a plain name (letters, digits, _ - +)", item);
                if (!labels.insert(planner.label).second)
                    r.fail(field, "label '" + planner.label + "' used twice: give each configuration a label",
                           item);
                planners.push_back(std::move(planner));
            }
            return planners;
        }

        PerturbationSpec readPerturbation(const FieldReader& r, const YAML::Node& node)
        {
            r.requireMap(node, "perturbation");
            r.allowOnly(node, "perturbation", {"count", "size", "seed", "attempts"});
            PerturbationSpec p;
            if (node["count"])
                p.count = static_cast<unsigned int>(r.count(node["count"], "perturbation.count", 0));
            if (p.count > 1000)
                r.fail("perturbation.count", "at most 1000 copies per query", node["count"]);
            if (node["size"])
                p.size = r.nonNegative(node["size"], "perturbation.size");
            if (p.count > 0 && !(p.size > 0.0))
                r.fail("perturbation.size", "must be positive when count is", node);
            if (node["seed"])
                p.seed = r.count(node["seed"], "perturbation.seed", 0);
            if (node["attempts"])
                p.attempts = static_cast<unsigned int>(r.count(node["attempts"], "perturbation.attempts", 1));
            return p;
        }

        TimingSpec readTiming(const FieldReader& r, const YAML::Node& node)
        {
            const std::string f = "time_parameterization";
            r.requireMap(node, f);
            r.allowOnly(node, f,
                        {"dt", "velocity_scale", "acceleration_scale", "default_velocity",
                         "default_acceleration", "acceleration_limits"});
            TimingSpec t;
            if (node["dt"])
                t.dt = r.positive(node["dt"], f + ".dt");
            if (node["velocity_scale"])
                t.velocityScale = r.positive(node["velocity_scale"], f + ".velocity_scale");
            if (node["acceleration_scale"])
                t.accelerationScale = r.positive(node["acceleration_scale"], f + ".acceleration_scale");
            if (node["default_velocity"])
                t.defaultVelocity = r.positive(node["default_velocity"], f + ".default_velocity");
            if (node["default_acceleration"])
                t.defaultAcceleration = r.positive(node["default_acceleration"], f + ".default_acceleration");
            if (const YAML::Node limits = node["acceleration_limits"])
            {
                r.requireMap(limits, f + ".acceleration_limits");
                for (const auto& entry : limits)
                {
                    const std::string joint = r.key(entry.first, f + ".acceleration_limits");
                    t.accelerationLimits.emplace_back(
                        joint, r.positive(entry.second, f + ".acceleration_limits." + joint));
                }
            }
            return t;
        }
    }  // namespace

    BenchmarkConfig parseBenchmarkConfig(const std::string& text, const std::string& file,
                                         const std::string& baseDir)
    {
        checkYamlAliases(text, file);
        YAML::Node root;
        try
        {
            root = YAML::Load(text);
        }
        catch (const YAML::Exception& e)
        {
            throw InputError(file + " (line " + std::to_string(e.mark.line + 1) + ")", "not YAML: " + e.msg);
        }
        const FieldReader r(file, baseDir);
        if (!root.IsMap())
            throw InputError(file, "expected a mapping with robot, problems and planners");
        r.allowOnly(root, "",
                    {"robot", "problems", "planners", "time_limit", "runs", "max_memory", "simplify", "seed",
                     "valid_segment_count_factor", "padding", "state_check", "motion_check", "perturbation",
                     "time_parameterization", "output"});
        BenchmarkConfig config;
        config.file = file;
        for (const char* required : {"robot", "problems", "planners"})
            if (!root[required])
                throw InputError(file + ": " + required, "missing");
        config.robot = readRobot(r, root["robot"]);
        config.problemSets = readProblems(r, root["problems"]);
        config.planners = readPlanners(r, root["planners"]);
        if (root["time_limit"])
            config.timeLimit = r.bounded(root["time_limit"], "time_limit", checkedPlanningTime);
        if (root["runs"])
            config.runs = static_cast<unsigned int>(r.count(root["runs"], "runs", 1));
        if (root["max_memory"])
            config.maxMemoryMb = r.positive(root["max_memory"], "max_memory");
        if (root["simplify"])
            config.simplify = r.boolean(root["simplify"], "simplify");
        if (root["seed"])
            config.seed = r.count(root["seed"], "seed", 0);
        if (root["valid_segment_count_factor"])
        {
            const std::uint64_t factor =
                r.count(root["valid_segment_count_factor"], "valid_segment_count_factor", 1);
            if (factor > MAX_VALID_SEGMENT_COUNT_FACTOR)
                r.fail("valid_segment_count_factor",
                       "at most " + std::to_string(MAX_VALID_SEGMENT_COUNT_FACTOR),
                       root["valid_segment_count_factor"]);
            config.validSegmentCountFactor = static_cast<unsigned int>(factor);
        }
        if (root["padding"])
            config.padding = r.bounded(root["padding"], "padding", checkedPadding);
        if (root["state_check"])
            config.validity.states = r.parsed(root["state_check"], "state_check", parseStateCheck);
        if (root["motion_check"])
            config.validity.motions = r.parsed(root["motion_check"], "motion_check", parseMotionCheck);
        if (root["perturbation"])
            config.perturbation = readPerturbation(r, root["perturbation"]);
        if (root["time_parameterization"])
            config.timing = readTiming(r, root["time_parameterization"]);
        if (root["output"])
            config.output = r.path(root["output"], "output");
        return config;
    }

    BenchmarkConfig loadBenchmarkConfig(const std::string& path)
    {
        const std::string text = readInputFile(path, "benchmark configuration");
        const std::string base = fs::absolute(fs::path(path)).parent_path().string();
        return parseBenchmarkConfig(text, path, base);
    }
}  // namespace ompl_mgs
