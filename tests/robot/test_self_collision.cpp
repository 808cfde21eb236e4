// Which link pairs the self-collision check tests: adjacency, SRDF, and the sampling rules without SRDF.

#include <catch2/catch.hpp>

#include <ompl_mgs/robot/RobotModel.h>

#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

namespace
{
    // base (box) - slide (prismatic x) - cart (box) ; base - fixed - mount (sphere far away, same body as
    // base); cart - hinge (revolute) - stick (no geometry) - fixed - tip (sphere); base - high (fixed) -
    // lamp, above all.
    const std::string robot = urdf(R"(
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="cart"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="mount"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="stick"/>
  <link name="tip"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="lamp"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="cart"/><axis xyz="1 0 0"/>
    <origin xyz="0.5 0 0"/><limit lower="-0.45" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="mount_joint" type="fixed"><parent link="base"/><child link="mount"/><origin xyz="-2 0 0"/></joint>
  <joint name="hinge" type="revolute"><parent link="cart"/><child link="stick"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="stick_tip" type="fixed"><parent link="stick"/><child link="tip"/><origin xyz="0.4 0 0"/></joint>
  <joint name="lamp_joint" type="fixed"><parent link="base"/><child link="lamp"/><origin xyz="0 0 5"/></joint>)");

    std::vector<std::pair<std::string, std::string>> named(const RobotModel& model)
    {
        std::vector<std::pair<std::string, std::string>> pairs;
        for (const auto& [a, b] : model.selfCollisionPairs())
            pairs.emplace_back(model.linkName(a), model.linkName(b));
        return pairs;
    }
}  // namespace

TEST_CASE("Self-collision pairs with an SRDF: all but adjacent and disabled", "[robot][selfcollision]")
{
    const auto all = RobotModel::fromStrings(robot, "<robot name=\"t\"/>", PackageResolver(), ".");
    // base, mount and lamp are one body; cart is adjacent to it; tip is adjacent to cart through the
    // geometry-less stick. Left: base-tip, mount-tip, lamp-tip (cart-tip adjacent).
    using P = std::pair<std::string, std::string>;
    auto pairs = named(*all);
    std::sort(pairs.begin(), pairs.end());
    CHECK(pairs == std::vector<P>{P{"base", "tip"}, P{"lamp", "tip"}, P{"mount", "tip"}});
    const int base = all->linkIndex("base"), tip = all->linkIndex("tip"), cart = all->linkIndex("cart");
    CHECK(all->selfCollisionEnabled(base, tip));
    CHECK(all->selfCollisionEnabled(tip, base));
    CHECK_FALSE(all->selfCollisionEnabled(base, cart));
    CHECK_FALSE(all->selfCollisionEnabled(base, base));
    CHECK_FALSE(all->selfCollisionEnabled(-1, base));

    const auto disabled = RobotModel::fromStrings(
        robot, R"(<robot name="t"><disable_collisions link1="tip" link2="lamp" reason="Never"/></robot>)",
        PackageResolver(), ".");
    pairs = named(*disabled);
    std::sort(pairs.begin(), pairs.end());
    CHECK(pairs == std::vector<P>{P{"base", "tip"}, P{"mount", "tip"}});
}

TEST_CASE("Self-collision pairs without an SRDF: sampled 'never' rule", "[robot][selfcollision]")
{
    // The tip (0.4 from the hinge) can reach the base box when the cart is near it; it can never reach the
    // lamp (5 m up) or the mount (2 m behind).
    const auto model = RobotModel::fromStrings(robot, "", PackageResolver(), ".");
    using P = std::pair<std::string, std::string>;
    CHECK(named(*model) == std::vector<P>{P{"base", "tip"}});
    // Deterministic: the same pairs on every load.
    const auto again = RobotModel::fromStrings(robot, "", PackageResolver(), ".");
    CHECK(again->selfCollisionPairs() == model->selfCollisionPairs());
}

TEST_CASE("Self-collision pairs without an SRDF: 'default' rule", "[robot][selfcollision]")
{
    // a and c are boxes about the same centre, c turning about it: they overlap in every pose. b (between
    // them, with geometry far away) keeps them from being adjacent.
    const std::string text = urdf(R"(
  <link name="a"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <link name="b"><collision><origin xyz="5 0 0"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="c"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="ab" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="bc" type="revolute"><parent link="b"/><child link="c"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)");
    const auto withSrdf = RobotModel::fromStrings(text, "<robot name=\"t\"/>", PackageResolver(), ".");
    CHECK(withSrdf->selfCollisionPairs() ==
          std::vector<std::pair<int, int>>{{withSrdf->linkIndex("a"), withSrdf->linkIndex("c")}});
    const auto sampled = RobotModel::fromStrings(text, "", PackageResolver(), ".");
    CHECK(sampled->selfCollisionPairs().empty());
}
