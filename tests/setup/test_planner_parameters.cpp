// Planner parameters parsed by us against the declared type and range, before OMPL's own parsing (which
// wraps, truncates and throws several lines of text).

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/setup/PlannerParameters.h>

#include <catch2/catch.hpp>

#include "support/InputErrorOf.h"

using namespace ompl_mgs;
using ompl_mgs::test::inputErrorOf;

namespace
{
    ompl::base::SpaceInformationPtr plane()
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        return std::make_shared<ompl::base::SpaceInformation>(space);
    }

    std::string errorOf(ompl::base::Planner& planner, const std::string& setting)
    {
        return inputErrorOf([&] { setPlannerParameters(planner, {setting}, "--param"); });
    }

    std::string valueOf(const ompl::base::Planner& planner, const std::string& key)
    {
        std::string value;
        REQUIRE(planner.params().getParam(key, value));
        return value;
    }
}  // namespace

TEST_CASE("Whole-number parameters: no wrapping, no truncation, no trailing text", "[setup][params]")
{
    MGS mgs(plane());
    const std::string maxNodes =
        "MGS parameter 'max_nodes' takes a whole number >= 0 that fits its type (0 to "
        "4294967295), got ";
    CHECK(errorOf(mgs, "max_nodes=-5") == "--param max_nodes=-5: " + maxNodes + "'-5'");
    CHECK(errorOf(mgs, "max_nodes=12abc") == "--param max_nodes=12abc: " + maxNodes + "'12abc'");
    CHECK(errorOf(mgs, "max_nodes=4294967296") ==
          "--param max_nodes=4294967296: " + maxNodes + "'4294967296'");
    CHECK(errorOf(mgs, "max_nodes=") == "--param max_nodes=: " + maxNodes + "''");
    CHECK(errorOf(mgs, "max_subgraphs=1.5").find("'max_subgraphs' takes a whole number") !=
          std::string::npos);
    // OMPL's stoul would print several lines of text for this; ours is one.
    const std::string abc = errorOf(mgs, "max_subgraphs=abc");
    CHECK(abc.find("got 'abc'") != std::string::npos);
    CHECK(abc.find('\n') == std::string::npos);
    // The declared range, "1:1:64".
    CHECK(errorOf(mgs, "max_subgraphs=65") ==
          "--param max_subgraphs=65: MGS parameter 'max_subgraphs' takes values in [1, 64] (its declared "
          "range), "
          "got '65'");
    setPlannerParameters(mgs, {"max_nodes=+7", "max_subgraphs=64"}, "--param");
    CHECK(valueOf(mgs, "max_nodes") == "7");
    CHECK(valueOf(mgs, "max_subgraphs") == "64");
}

TEST_CASE("Real, boolean and text parameters; the setters' own refusals", "[setup][params]")
{
    MGS mgs(plane());
    CHECK(errorOf(mgs, "epsilon=nan") ==
          "--param epsilon=nan: MGS parameter 'epsilon' takes a finite number, got 'nan'");
    CHECK(errorOf(mgs, "epsilon=1e999").find("takes a finite number") != std::string::npos);
    CHECK(errorOf(mgs, "epsilon=0.5").find("takes values in [1, 1000] (its declared range)") !=
          std::string::npos);
    // connect_radius declares [-1, 1000]: -1 is MGS's "no radius", -5 is not a radius.
    CHECK(errorOf(mgs, "connect_radius=-5").find("takes values in [-1, 1000]") != std::string::npos);
    setPlannerParameters(mgs, {"connect_radius=-1", "epsilon=2.5e1", "lazy_edges=false", "reopen=TRUE"},
                         "--param");
    CHECK(valueOf(mgs, "connect_radius") == "-1");
    CHECK(valueOf(mgs, "epsilon") == "25");
    CHECK(valueOf(mgs, "lazy_edges") == "0");
    CHECK(valueOf(mgs, "reopen") == "1");
    CHECK(errorOf(mgs, "lazy_edges=yes") ==
          "--param lazy_edges=yes: MGS parameter 'lazy_edges' takes true or false, "
          "got 'yes'");
    // Text is the planner's to judge: its InputError keeps our where.
    CHECK(errorOf(mgs, "root_selection=bogus")
              .rfind("--param root_selection=bogus: MGS: root_selection: ", 0) == 0);
    CHECK(errorOf(mgs, "nothing=1").rfind("--param nothing=1: MGS has no parameter 'nothing' (valid: ", 0) ==
          0);
    CHECK(errorOf(mgs, "epsilon") == "--param epsilon: 'epsilon' is not KEY=VALUE");
    CHECK(errorOf(mgs, "=3") == "--param =3: '=3' is not KEY=VALUE");
}

TEST_CASE("OMPL's planners: their declared ranges hold too", "[setup][params]")
{
    ompl::geometric::RRTConnect rrt(plane());
    CHECK(errorOf(rrt, "range=-1") ==
          "--param range=-1: RRTConnect parameter 'range' takes values in [0, 10000] (its declared range), "
          "got '-1'");
    CHECK(errorOf(rrt, "range=inf").find("takes a finite number") != std::string::npos);
    CHECK(errorOf(rrt, "intermediate_states=2").find("takes true or false") != std::string::npos);
    setPlannerParameters(rrt, {"range=0.5"}, "--param");
    CHECK(rrt.getRange() == 0.5);
    ompl::geometric::BiTRRT bitrrt(plane());
    setPlannerParameter(bitrrt, "temp_change_factor", "0.2",
                        "cfg.yaml: planners[1].params.temp_change_factor");
    CHECK(
        inputErrorOf([&] { setPlannerParameter(bitrrt, "range", "x", "cfg.yaml: planners[1].params.range"); })
            .rfind("cfg.yaml: planners[1].params.range: BiTRRT parameter 'range' takes a finite number", 0) ==
        0);
}
