#include <ompl/base/SpaceInformation.h>
#include <ompl_mgs/robot/FastKinematics.h>
#include <ompl_mgs/scene/RobotMotionValidator.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "CheckerScratch.h"

namespace ompl_mgs
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        /// Cover clearances below this (metres) get FCL's exact distance when a certificate needs more.
        constexpr double kExactBelow = 1e-3;
    }  // namespace

    /// One motion check: the borrowed scratch set, the motion's bounds and the evaluated states' records.
    struct RobotMotionValidator::Run
    {
        const RobotValidityChecker& checker;
        RobotValidityChecker::Scratch& scratch;
        MotionWork& work;
        const CoverChecker& covers;
        const ompl::base::StateSpace& space;
        const ompl::base::State* s1;
        const ompl::base::State* s2;
        std::size_t worldCount{covers.worldEntries()};
        std::size_t selfCount{covers.selfPairCount()};
        std::size_t stride{worldCount + selfCount};
        int records{0};
        int posed{-1};  ///< the record whose link poses scratch.linkPoses holds

        // data() + offset, not operator[]: a robot without collision bodies has stride 0 and empty records.
        double* record(int r) { return work.records.data() + static_cast<std::size_t>(r) * stride; }

        int newRecord(double t)
        {
            const std::size_t need = static_cast<std::size_t>(records + 1) * stride;
            if (work.records.size() < need)
            {
                // Grows to the longest motion seen, then stays.
                work.records.resize(std::max(need, 2 * work.records.size()));
                work.reached.resize(work.records.size());
            }
            // Sized by the record count itself, so that it grows when stride is 0 too.
            if (work.recordT.size() <= static_cast<std::size_t>(records))
                work.recordT.resize(std::max<std::size_t>(2 * work.recordT.size(), 16));
            std::fill(record(records), record(records) + stride, kInfinity);
            std::fill(reached(records), reached(records) + stride, -kInfinity);  // nothing refined yet
            // Local motion bounds: the record's link poses, and its levers when asked for.
            const auto grow = [&](auto& buffer, std::size_t perRecord)
            {
                const std::size_t size = static_cast<std::size_t>(records + 1) * perRecord;
                if (buffer.size() < size)
                    buffer.resize(std::max(size, 2 * buffer.size()));
            };
            grow(work.levers, covers.motionTerms().size());
            grow(work.leversDone, covers.treeCount());
            grow(work.recordPoses, checker.model_->linkCount());
            std::fill_n(work.leversDone.begin() + static_cast<std::ptrdiff_t>(records * covers.treeCount()),
                        covers.treeCount(), 0);
            work.recordT[static_cast<std::size_t>(records)] = t;
            return records++;
        }

        /// Per record: its link poses (kept for the local motion bounds).
        Eigen::Isometry3d* recordPoses(int r)
        {
            return work.recordPoses.data() + static_cast<std::size_t>(r) * checker.model_->linkCount();
        }

        /// Per record and entry: the target its clearance was refined to.
        double* reached(int r) { return work.reached.data() + static_cast<std::size_t>(r) * stride; }

        /// The motion's bounds: per body and pair, the most it moves from s1 to s2; which of them move.
        void prepare()
        {
            const std::size_t n = checker.model_->variableCount();
            work.from.resize(n);
            work.to.resize(n);
            checker.mapping_.toFull(space, s1, work.from.data());
            checker.mapping_.toFull(space, s2, work.to.data());
            // Each group variable's step, once (SO2 components interpolate the short way round).
            const std::vector<int>& variables = checker.group_.variables;
            work.steps.resize(variables.size());
            for (std::size_t k = 0; k < variables.size(); ++k)
            {
                const auto v = static_cast<std::size_t>(variables[k]);
                double step = work.to[v] - work.from[v];
                if (checker.model_->variableIsAngle(v))
                    step = std::remainder(step, 2.0 * M_PI);
                work.steps[k] = std::abs(step);
            }
            const auto motion = [&](const double* coefficients)
            {
                double m = 0.0;
                for (std::size_t k = 0; k < work.steps.size(); ++k)
                    if (work.steps[k] != 0.0)  // an unmoved joint adds nothing, even with an unbounded reach
                        m += work.steps[k] * coefficients[k];
                return m;
            };
            // Per term, how far the later joints of its tree's path move the tree over the whole motion.
            work.suffix.resize(covers.motionTerms().size());
            covers.motionSuffix(work.steps.data(), work.suffix.data());
            work.worldMotion.resize(worldCount);
            work.worldActive.resize(worldCount);
            work.worldTarget.resize(worldCount);
            for (std::size_t e = 0; e < worldCount; ++e)
            {
                work.worldMotion[e] = motion(covers.worldMotion(e));
                work.worldActive[e] = work.worldMotion[e] > 0.0 ? 1 : 0;
            }
            work.selfMotion.resize(selfCount);
            work.selfActive.resize(selfCount);
            work.selfTarget.resize(selfCount);
            for (std::size_t p = 0; p < selfCount; ++p)
            {
                work.selfMotion[p] = motion(covers.selfMotion(p));
                work.selfActive[p] = work.selfMotion[p] > 0.0 ? 1 : 0;
            }
            if (work.allActive.size() != std::max(worldCount, selfCount))
                work.allActive.assign(std::max(worldCount, selfCount), 1);
            work.queue.clear();
            work.head = 0;
        }

        void place(double t)
        {
            if (t <= 0.0)
                checker.mapping_.toFull(space, s1, scratch.positions.data());
            else if (t >= 1.0)
                checker.mapping_.toFull(space, s2, scratch.positions.data());
            else
            {
                space.interpolate(s1, s2, t, work.state);
                checker.mapping_.toFull(space, work.state, scratch.positions.data());
            }
        }

        /// Checks the state at fraction t into record r: its validity (fcl: FCL decides what the covers
        /// leave open; else only proven contacts make it invalid) and the clearances the check found on the
        /// way. all: every body and pair, else only those the motion moves.
        bool evaluate(double t, int r, bool all, bool fcl)
        {
            place(t);
            scratch.counters.add(Counter::MotionStates);
            if (checker.checkLimits(scratch.positions.data()).kind !=
                    RobotValidityChecker::Finding::Kind::None ||
                checker.staticFinding_.kind != RobotValidityChecker::Finding::Kind::None)
                return false;
            checker.fast_->compute(scratch.positions.data(), scratch.linkPoses.data());
            posed = r;
            std::copy(scratch.linkPoses.begin(), scratch.linkPoses.end(), recordPoses(r));
            // Clearances as far as the validity check goes; certified() refines the ones it needs.
            CoverChecker::Query query;
            query.worldClearance = record(r);
            query.selfClearance = record(r) + worldCount;
            query.worldActive = all ? work.allActive.data() : work.worldActive.data();
            query.selfActive = all ? work.allActive.data() : work.selfActive.data();
            const bool coversValid = covers.decide(scratch.work, scratch.linkPoses.data(), query);
            if (checker.check_ == StateCheck::Fcl && fcl)
            {
                // FCL decides the state; the covers only give the clearances (none after a contact).
                if (!coversValid)
                    std::fill(record(r), record(r) + stride, -kInfinity);
                return checker.evaluateFcl(scratch).kind == RobotValidityChecker::Finding::Kind::None;
            }
            if (!coversValid)
                return false;
            if (!fcl || (scratch.work.worldUndecided.empty() && scratch.work.selfUndecided.empty()))
                return true;
            return checker.undecidedPairs(scratch).kind == RobotValidityChecker::Finding::Kind::None;
        }

        /// Tree t's levers at record r (CoverChecker::treeLevers), computed when first asked for.
        const double* levers(int r, int t)
        {
            double* out = work.levers.data() + static_cast<std::size_t>(r) * covers.motionTerms().size();
            std::uint8_t& done = work.leversDone[static_cast<std::size_t>(r) * covers.treeCount() +
                                                 static_cast<std::size_t>(t)];
            if (!done)
            {
                covers.treeLevers(t, recordPoses(r), out);
                done = 1;
            }
            return out;
        }

        /// CoverChecker::localMotion of entry i over the segment of length span between records r0 and r1.
        double localNeed(std::size_t i, int r0, int r1, double span)
        {
            const auto part = [&](const CoverChecker::TermSpan& terms)
            {
                return covers.localMotion(terms, levers(r0, terms.tree), levers(r1, terms.tree),
                                          work.steps.data(), work.suffix.data(), span);
            };
            double motion;
            if (i < worldCount)
                motion = part(covers.worldTerms(i));
            else
            {
                const auto& [a, b] = covers.selfTerms(i - worldCount);
                motion = part(a) + part(b);
            }
            return span * motion + CoverChecker::kMargin;
        }

        /// Evaluates an end of the motion (t = 0 or 1) in full into record r, or copies it from the last ends
        /// this scratch set evaluated when its positions and fcl are the same: the same values either way,
        /// since the copies are taken before any refinement.
        bool evaluateEnd(double t, int r, bool fcl)
        {
            const std::vector<double>& positions = t <= 0.0 ? work.from : work.to;
            for (const MotionWork::End& end : work.ends)
                if (end.used && end.fcl == fcl && end.positions == positions)
                {
                    std::copy(end.record.begin(), end.record.end(), record(r));
                    std::copy(end.poses.begin(), end.poses.end(), recordPoses(r));
                    return end.valid;
                }
            const bool valid = evaluate(t, r, true, fcl);
            MotionWork::End& end = work.ends[work.nextEnd];
            work.nextEnd = 1 - work.nextEnd;
            end.used = true;
            end.fcl = fcl;
            end.valid = valid;
            end.positions = positions;
            end.record.assign(record(r), record(r) + stride);
            end.poses.assign(recordPoses(r), recordPoses(r) + checker.model_->linkCount());
            return valid;
        }

        /// What refinement reached after an exact distance asked for target (below = target + kMargin): the
        /// target when the distance got there (it may have stopped early), else all there is (it is exact).
        static double exactUnless(double exact, double target)
        {
            return exact - CoverChecker::kMargin >= target ? target : kInfinity;
        }

        /// Refines the clearance of entry i (world entries first, then self pairs) at record r up to target;
        /// false when it was refined that far already or holds that much.
        bool refine(int r, std::size_t i, double target)
        {
            double& reachedSoFar = reached(r)[i];
            if (reachedSoFar >= target || record(r)[i] >= target)  // refined that far, or there already
                return false;
            if (posed != r)
            {
                // The positions for FCL, the record's kept link poses for the covers.
                place(work.recordT[static_cast<std::size_t>(r)]);
                std::copy(recordPoses(r), recordPoses(r) + checker.model_->linkCount(),
                          scratch.linkPoses.begin());
                posed = r;
                covers.forgetCentres(scratch.work);
            }
            // Capsules and spheres among solids, or against each other or a box: their exact distance
            // (stopping at the target) costs less than refining the covers.
            const auto takeExact = [&](double exact)
            {
                reachedSoFar = exactUnless(exact, target);
                record(r)[i] = std::max(record(r)[i], exact - CoverChecker::kMargin);
                return true;
            };
            if (i < worldCount && checker.closedFormWorldClearance(covers.worldBody(i)))
                return takeExact(checker.exactWorldClearance(scratch, covers.worldBody(i),
                                                             target + CoverChecker::kMargin));
            if (i >= worldCount)
            {
                const auto [a, b] = covers.selfPair(i - worldCount);
                if (checker.closedFormSelfDistance(a, b))
                    return takeExact(
                        checker.exactSelfDistance(scratch, a, b, target + CoverChecker::kMargin));
            }
            double refined =
                i < worldCount ? covers.worldEntryClearance(scratch.work, scratch.linkPoses.data(), i, target)
                               : covers.selfPairClearance(scratch.work, scratch.linkPoses.data(),
                                                          i - worldCount, target);
            reachedSoFar = target;
            bool cheapExact;
            if (i < worldCount)
                cheapExact = checker.cheapWorldClearance(covers.worldBody(i));
            else
            {
                const auto [a, b] = covers.selfPair(i - worldCount);
                cheapExact = checker.cheapSelfDistance(a, b);
            }
            if (refined < (cheapExact ? target : std::min(target, kExactBelow)) && refined != -kInfinity)
            {
                // Near contact the covers' volume excess keeps their bound at or below zero (a padded hand
                // beside a shelf board could then never leave), and splitting the segment cannot help: the
                // body's exact distance, once. Spheres and capsules have it in closed form (cheaper than the
                // covers), other primitives from FCL's GJK (a few microseconds); FCL's costs ~100 covers'
                // worth for meshes, so only below kExactBelow there. It is as far as refinement goes (or,
                // when it reaches the target, far enough); scratch.linkPoses still hold poses of r.
                double exact;
                const double below = target + CoverChecker::kMargin;
                if (i < worldCount)
                    exact = checker.exactWorldClearance(scratch, covers.worldBody(i), below);
                else
                {
                    const auto [a, b] = covers.selfPair(i - worldCount);
                    exact = checker.exactSelfDistance(scratch, a, b, below);
                }
                refined = std::max(refined, exact - CoverChecker::kMargin);
                reachedSoFar = exactUnless(exact, target);
            }
            record(r)[i] = std::max(record(r)[i], refined);
            return true;
        }

        /// Whether every moving body and pair keeps clear over the segment of length span between records,
        /// refining the end states' clearances where the first ones fall short.
        bool certified(int r0, int r1, double span)
        {
            const auto need = [&](std::size_t i)
            {
                const double motion = i < worldCount ? work.worldMotion[i] : work.selfMotion[i - worldCount];
                return span * motion + CoverChecker::kMargin;
            };
            const auto active = [&](std::size_t i)
            {
                return i < worldCount ? work.worldActive[i] != 0 : work.selfActive[i - worldCount] != 0;
            };
            // The global bound first (cheap), the local one where it falls short.
            work.short_.clear();
            work.shortNeed.clear();
            for (std::size_t i = 0; i < stride; ++i)
            {
                if (!active(i))
                    continue;
                const double sum = record(r0)[i] + record(r1)[i];
                if (sum > need(i))
                    continue;
                const double local = std::min(need(i), localNeed(i, r0, r1, span));
                if (sum > local)
                    continue;
                work.short_.push_back(static_cast<int>(i));
                work.shortNeed.push_back(local);
            }
            if (work.short_.empty())
                return true;
            // Entry by entry, the first end refined to half the need and the second to what is left. The
            // shortest entry first: where the certificate fails it mostly fails there, and the other entries
            // are then left as they are (a failed certificate used to refine every entry at the first end,
            // mostly in vain on long motions: two thirds of the exact distances on a mobile base's RRT
            // motions).
            std::size_t shortest = 0;
            double most = -kInfinity;
            for (std::size_t k = 0; k < work.short_.size(); ++k)
            {
                const int i = work.short_[k];
                const double deficit = work.shortNeed[k] - record(r0)[i] - record(r1)[i];
                if (deficit > most)
                {
                    most = deficit;
                    shortest = k;
                }
            }
            std::swap(work.short_[0], work.short_[shortest]);
            std::swap(work.shortNeed[0], work.shortNeed[shortest]);
            const auto half = [&](std::size_t k)
            {
                return 0.5 * work.shortNeed[k] + CoverChecker::kMargin;
            };
            for (std::size_t k = 0; k < work.short_.size(); ++k)
            {
                const int i = work.short_[k];
                refine(r0, static_cast<std::size_t>(i), half(k));
                // What the second end needs, given the first (more than half when the first fell short),
                // and then the first end again when the second fell short (near a wall one end may
                // have almost nothing, the other almost all).
                const auto rest = [&](int r)
                {
                    return work.shortNeed[k] - record(r)[i] + CoverChecker::kMargin;
                };
                refine(r1, static_cast<std::size_t>(i), rest(r0));
                if (!(record(r0)[i] + record(r1)[i] > work.shortNeed[k]))
                    refine(r0, static_cast<std::size_t>(i), rest(r1));
                if (!(record(r0)[i] + record(r1)[i] > work.shortNeed[k]))
                    return false;
            }
            return true;
        }

        void push(const MotionWork::Interval& interval)
        {
            if (work.head == work.queue.size())
            {
                work.queue.clear();
                work.head = 0;
            }
            work.queue.push_back(interval);
        }

        /// Coarse to fine over the intervals queued (breadth first, so collisions anywhere show up early).
        /// Sampled: only the resolution's states are looked at; certified: intervals are split further
        /// until certified, within budget evaluations.
        bool run(MotionCheck mode, int segments, int budget)
        {
            int evaluations = records;
            while (work.head < work.queue.size())
            {
                const MotionWork::Interval interval = work.queue[work.head++];
                const double span = interval.t1 - interval.t0;
                if (certified(interval.r0, interval.r1, span))
                {
                    scratch.counters.add(Counter::CertifiedSegments);
                    continue;
                }
                double t = 0.0;
                int middle = -1;
                if (interval.i0 >= 0 && interval.i1 - interval.i0 >= 2)
                {
                    middle = (interval.i0 + interval.i1) / 2;
                    t = static_cast<double>(middle) / segments;
                }
                else if (mode == MotionCheck::Sampled)
                    continue;  // no state of the resolution inside
                else if (span * segments < kFinestStep || evaluations >= budget)
                {
                    scratch.counters.add(Counter::Uncertifiable);
                    return false;
                }
                else
                {
                    t = 0.5 * (interval.t0 + interval.t1);
                    scratch.counters.add(Counter::FinerStates);
                }
                const int r = newRecord(t);
                ++evaluations;
                if (!evaluate(t, r, false, true))
                    return false;
                push({interval.t0, t, interval.r0, r, middle >= 0 ? interval.i0 : -1, middle});
                push({t, interval.t1, r, interval.r1, middle, middle >= 0 ? interval.i1 : -1});
            }
            return true;
        }
    };

    RobotMotionValidator::RobotMotionValidator(ompl::base::SpaceInformation* si,
                                               std::shared_ptr<const RobotValidityChecker> checker,
                                               MotionCheck mode)
        : ompl::base::MotionValidator(si), checker_(std::move(checker)), mode_(mode)
    {
        if (!checker_)
            throw std::invalid_argument("RobotMotionValidator: a checker is required");
    }

    RobotMotionValidator::Run RobotMotionValidator::start(RobotValidityChecker::Scratch& scratch,
                                                          const ompl::base::State* s1,
                                                          const ompl::base::State* s2) const
    {
        const CoverChecker& covers = checker_->covers();
        if (!scratch.workReady)
        {
            covers.prepare(scratch.work);
            scratch.workReady = true;
        }
        if (!scratch.motion)
            scratch.motion = std::make_unique<MotionWork>(si_->getStateSpace());
        Run run{*checker_, scratch, *scratch.motion, covers, *si_->getStateSpace(), s1, s2};
        run.prepare();
        scratch.counters.add(Counter::Motions);
        return run;
    }

    bool RobotMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const
    {
        std::unique_ptr<RobotValidityChecker::Scratch> scratch = checker_->acquire();
        const ompl::base::StateSpace& space = *si_->getStateSpace();
        Run run = start(*scratch, s1, s2);

        const int segments = std::max(1u, space.validSegmentCount(s1, s2));
        // Both ends are checked in full (every body, every pair): what the motion does not move is decided
        // there for the whole motion. Sampled mode takes s1 as valid (OMPL's contract) and only wants its
        // clearances.
        const int first = run.newRecord(0.0);
        const bool firstValid = run.evaluateEnd(0.0, first, mode_ == MotionCheck::Certified);
        bool valid = firstValid || mode_ == MotionCheck::Sampled;
        if (!firstValid)
            std::fill(run.record(first), run.record(first) + run.stride, -kInfinity);
        int last = -1;
        if (valid)
        {
            last = run.newRecord(1.0);
            valid = run.evaluateEnd(1.0, last, true);
        }
        if (valid)
        {
            run.push({0.0, 1.0, first, last, 0, segments});
            valid = run.run(mode_, segments, 4 * segments + 64);
        }
        if (!valid)
            scratch->counters.add(Counter::InvalidMotions);
        checker_->release(std::move(scratch));
        return valid;
    }

    bool RobotMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                           std::pair<ompl::base::State*, double>& lastValid) const
    {
        std::unique_ptr<RobotValidityChecker::Scratch> scratch = checker_->acquire();
        const ompl::base::StateSpace& space = *si_->getStateSpace();
        Run run = start(*scratch, s1, s2);

        // In order: each state of the resolution, and (certified) each segment between two of them.
        const int segments = std::max(1u, space.validSegmentCount(s1, s2));
        int previous = run.newRecord(0.0);
        bool valid =
            run.evaluateEnd(0.0, previous, mode_ == MotionCheck::Certified) || mode_ == MotionCheck::Sampled;
        int lastGood = 0;
        for (int i = 1; valid && i <= segments; ++i)
        {
            const int r = run.newRecord(static_cast<double>(i) / segments);
            valid = i == segments ? run.evaluateEnd(1.0, r, true)
                                  : run.evaluate(static_cast<double>(i) / segments, r, true, true);
            if (valid && mode_ == MotionCheck::Certified)
            {
                run.push({static_cast<double>(i - 1) / segments, static_cast<double>(i) / segments, previous,
                          r, -1, -1});
                valid = run.run(mode_, segments, run.records + 4 * segments + 64);
            }
            if (valid)
                lastGood = i;
            previous = r;
        }
        if (!valid)
        {
            scratch->counters.add(Counter::InvalidMotions);
            const double t = static_cast<double>(lastGood) / segments;
            if (lastValid.first != nullptr)
                space.interpolate(s1, s2, t, lastValid.first);
            lastValid.second = t;
        }
        checker_->release(std::move(scratch));
        return valid;
    }
}  // namespace ompl_mgs
