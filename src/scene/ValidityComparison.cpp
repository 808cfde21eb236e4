#include <ompl_mgs/PortableRandom.h>
#include <ompl_mgs/scene/RobotMotionValidator.h>
#include <ompl_mgs/scene/ValidityComparison.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace ompl_mgs
{
    ComparisonResult& ComparisonResult::operator+=(const ComparisonResult& other)
    {
        states += other.states;
        nearStates += other.nearStates;
        referenceValid += other.referenceValid;
        disagreements += other.disagreements;
        toleranceDisagreements += other.toleranceDisagreements;
        motions += other.motions;
        referenceValidMotions += other.referenceValidMotions;
        motionDisagreements += other.motionDisagreements;
        certifiedButInvalid += other.certifiedButInvalid;
        certifiedValid += other.certifiedValid;
        for (const std::string& e : other.examples)
            if (examples.size() < 10)
                examples.push_back(e);
        return *this;
    }

    namespace
    {
        class Comparison
        {
          public:
            Comparison(const ProblemContext& reference, const ProblemContext& candidate,
                       const ComparisonSettings& s)
                : reference_(reference), candidate_(candidate), settings_(s), engine_(s.seed)
            {
                const RobotModel& robot = *reference.robot;
                for (const int v : reference.group.variables)
                {
                    const auto i = static_cast<std::size_t>(v);
                    const bool angle = robot.variableIsAngle(i);
                    lower_.push_back(angle ? -M_PI : robot.variableLower(i));
                    upper_.push_back(angle ? M_PI : robot.variableUpper(i));
                }
            }

            ComparisonResult run()
            {
                for (std::size_t i = 0; i < settings_.randomStates; ++i)
                {
                    const std::vector<double> q = randomPositions();
                    compare(q, randomDirection());
                }
                while (result_.nearStates < settings_.nearStates && nearContact())
                {
                }
                compareMotions();
                return result_;
            }

          private:
            double uniform() { return uniformUnit(engine_); }

            std::vector<double> randomPositions()
            {
                std::vector<double> q = reference_.startPositions;
                const auto& variables = reference_.group.variables;
                for (std::size_t k = 0; k < variables.size(); ++k)
                    q[static_cast<std::size_t>(variables[k])] =
                        lower_[k] + uniform() * (upper_[k] - lower_[k]);
                return q;
            }

            /// A unit direction over the group's variables (full-position layout, zero elsewhere).
            std::vector<double> randomDirection()
            {
                std::vector<double> d(reference_.startPositions.size(), 0.0);
                double norm = 0.0;
                for (const int v : reference_.group.variables)
                {
                    const double x = uniform() - 0.5;
                    d[static_cast<std::size_t>(v)] = x;
                    norm += x * x;
                }
                for (double& x : d)
                    x /= std::sqrt(std::max(norm, 1e-300));
                return d;
            }

            std::vector<double> along(const std::vector<double>& q, const std::vector<double>& d,
                                      double t) const
            {
                std::vector<double> p = q;
                for (std::size_t k = 0; k < reference_.group.variables.size(); ++k)
                {
                    const auto v = static_cast<std::size_t>(reference_.group.variables[k]);
                    p[v] = std::clamp(q[v] + t * d[v], lower_[k], upper_[k]);
                }
                return p;
            }

            /// Both checkers on q; a disagreement is listed apart when the reference itself answers
            /// differently 1e-7 rad away along d (a contact within FCL's tolerance).
            void compare(const std::vector<double>& q, const std::vector<double>& d)
            {
                ++result_.states;
                const bool expected = reference_.checker->isValidFull(q.data());
                const bool answer = candidate_.checker->isValidFull(q.data());
                result_.referenceValid += expected ? 1 : 0;
                if (expected == answer)
                    return;
                const bool nearTolerance =
                    reference_.checker->isValidFull(along(q, d, 1e-7).data()) != expected ||
                    reference_.checker->isValidFull(along(q, d, -1e-7).data()) != expected;
                ++(nearTolerance ? result_.toleranceDisagreements : result_.disagreements);
                if (result_.examples.size() < 10)
                {
                    std::ostringstream text;
                    text.precision(17);
                    text << (nearTolerance ? "tolerance " : "") << "reference "
                         << (expected ? "valid" : "invalid") << " at";
                    for (const int v : reference_.group.variables)
                        text << ' ' << q[static_cast<std::size_t>(v)];
                    result_.examples.push_back(text.str());
                }
            }

            /// One bisection between a valid and an invalid state of the reference, and the states around
            /// the boundary it finds. False when no such pair turns up.
            bool nearContact()
            {
                std::vector<double> valid, invalid;
                for (int attempt = 0; attempt < 200 && (valid.empty() || invalid.empty()); ++attempt)
                {
                    std::vector<double> q = randomPositions();
                    (reference_.checker->isValidFull(q.data()) ? valid : invalid) = std::move(q);
                }
                if (valid.empty() || invalid.empty())
                    return false;
                std::vector<double> d(valid.size(), 0.0);
                double length = 0.0;
                for (std::size_t i = 0; i < d.size(); ++i)
                {
                    d[i] = invalid[i] - valid[i];
                    length += d[i] * d[i];
                }
                length = std::sqrt(length);
                for (double& x : d)
                    x /= length;
                double lo = 0.0, hi = length;  // valid at lo, invalid at hi
                for (int i = 0; i < 48 && hi - lo > 1e-12; ++i)
                {
                    const double mid = 0.5 * (lo + hi);
                    (reference_.checker->isValidFull(along(valid, d, mid).data()) ? lo : hi) = mid;
                }
                for (const double offset : {0.0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2})
                    for (const double sign : {-1.0, 1.0})
                        if (result_.nearStates < settings_.nearStates && (offset > 0.0 || sign > 0.0))
                        {
                            compare(along(valid, d, (sign > 0.0 ? hi : lo) + sign * offset), d);
                            ++result_.nearStates;
                        }
                if (result_.nearStates < settings_.nearStates)
                {
                    compare(along(valid, d, lo), d);
                    ++result_.nearStates;
                }
                return true;
            }

            void compareMotions()
            {
                const auto& space = reference_.space;
                RobotMotionValidator sampled(candidate_.si.get(), candidate_.checker, MotionCheck::Sampled);
                RobotMotionValidator certified(candidate_.si.get(), candidate_.checker,
                                               MotionCheck::Certified);
                ompl::base::ScopedState<> from(space), to(space);
                for (std::size_t m = 0; m < settings_.motions; ++m)
                {
                    std::vector<double> a;
                    for (int attempt = 0; attempt < 1000 && a.empty(); ++attempt)
                    {
                        std::vector<double> q = randomPositions();
                        if (reference_.checker->isValidFull(q.data()))
                            a = std::move(q);
                    }
                    if (a.empty())
                        return;
                    const std::vector<double> b =
                        along(a, randomDirection(), settings_.maxMotion * uniform());
                    reference_.checker->mapping().fromFull(*space, a.data(), from.get());
                    reference_.checker->mapping().fromFull(*space, b.data(), to.get());
                    ++result_.motions;
                    const bool expected = reference_.si->checkMotion(from.get(), to.get());
                    result_.referenceValidMotions += expected ? 1 : 0;
                    if (sampled.checkMotion(from.get(), to.get()) != expected)
                        ++result_.motionDisagreements;
                    if (certified.checkMotion(from.get(), to.get()))
                    {
                        ++result_.certifiedValid;
                        if (!expected)
                            ++result_.certifiedButInvalid;
                    }
                }
            }

            const ProblemContext& reference_;
            const ProblemContext& candidate_;
            ComparisonSettings settings_;
            std::mt19937 engine_;
            std::vector<double> lower_, upper_;
            ComparisonResult result_;
        };
    }  // namespace

    ComparisonResult compareValidity(const ProblemContext& reference, const ProblemContext& candidate,
                                     const ComparisonSettings& settings)
    {
        return Comparison(reference, candidate, settings).run();
    }
}  // namespace ompl_mgs
