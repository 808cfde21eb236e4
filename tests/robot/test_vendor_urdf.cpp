// Robots in the forms their vendors ship (tests/robot/urdf_corpus: hand-written URDFs in the style of
// franka_description, ur_description, kortex_description + Robotiq, fetch_description, the PR2 and
// Clearpath's bases): each must load, and its forward kinematics and collision geometry must be what the
// file says.

#include <ompl_mgs/InputError.h>
#include <ompl_mgs/robot/RobotModel.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "robot/KinematicsReference.h"
#include "robot/RobotTestFiles.h"

using namespace ompl_mgs;
using namespace ompl_mgs_test;

namespace
{
    std::string corpusDir()
    {
        return std::string(OMPL_MGS_SOURCE_DIR) + "/tests/robot/urdf_corpus";
    }

    /// Loads a corpus file without SRDF. @CORPUS_DIR@ (in absolute and file:// mesh paths) becomes the corpus
    /// folder; every vendor package:// name points at it too.
    std::shared_ptr<const RobotModel> loadCorpus(const std::string& name)
    {
        std::ifstream in(corpusDir() + "/" + name);
        REQUIRE(in);
        std::stringstream text;
        text << in.rdbuf();
        std::string urdfText = text.str();
        const std::string marker = "@CORPUS_DIR@";
        for (std::size_t at = urdfText.find(marker); at != std::string::npos; at = urdfText.find(marker, at))
            urdfText.replace(at, marker.size(), corpusDir());
        const std::string path = writeFile(scratchDir("vendor_" + name), name, urdfText);
        PackageResolver packages;
        packages.useRosPackagePath(false);
        for (const char* package : {"franka_description", "ur_description", "kortex_description",
                                    "robotiq_description", "fetch_description", "pr2_description"})
            packages.addPackage(package, corpusDir());
        return RobotModel::load(path, "", packages);
    }

    std::vector<Eigen::Isometry3d> poses(const RobotModel& model, const std::vector<double>& q)
    {
        std::vector<Eigen::Isometry3d> out(model.linkCount());
        model.forwardKinematics(q.data(), out.data());
        return out;
    }

    const Eigen::Isometry3d& pose(const RobotModel& model, const std::vector<Eigen::Isometry3d>& all,
                                  const std::string& link)
    {
        const int index = model.linkIndex(link);
        REQUIRE(index >= 0);
        return all[static_cast<std::size_t>(index)];
    }

    void checkSame(const Eigen::Isometry3d& actual, const Eigen::Isometry3d& expected,
                   double tolerance = 1e-9)
    {
        CHECK((actual.translation() - expected.translation()).norm() < tolerance);
        CHECK((actual.linear() - expected.linear()).norm() < tolerance);
    }

    Eigen::Isometry3d rotation(double angle, const Eigen::Vector3d& axis)
    {
        return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis.normalized()));
    }

    Eigen::Isometry3d translation(const Eigen::Vector3d& offset)
    {
        return Eigen::Isometry3d(Eigen::Translation3d(offset));
    }

    /// The extent of one collision shape of a link (its local box, before the shape's origin).
    Eigen::Vector3d extent(const RobotModel& model, const std::string& link, std::size_t shape)
    {
        const auto& shapes = model.collisionGeometry(static_cast<std::size_t>(model.linkIndex(link)));
        REQUIRE(shape < shapes.size());
        shapes[shape].geometry->computeLocalAABB();
        return shapes[shape].geometry->aabb_local.max_ - shapes[shape].geometry->aabb_local.min_;
    }

    std::size_t shapeCount(const RobotModel& model, const std::string& link)
    {
        return model.collisionGeometry(static_cast<std::size_t>(model.linkIndex(link))).size();
    }

    std::vector<double> positions(const RobotModel& model,
                                  const std::vector<std::pair<std::string, double>>& set)
    {
        std::vector<double> q = model.defaultPositions();
        for (const auto& [name, value] : set)
        {
            const int v = model.variableIndex(name);
            REQUIRE(v >= 0);
            q[static_cast<std::size_t>(v)] = value;
        }
        return q;
    }
}  // namespace

TEST_CASE("Franka Panda in franka_description's form: zero axis on a fixed joint, safety controllers",
          "[robot][urdf][vendor]")
{
    const auto model = loadCorpus("franka_form.urdf");
    REQUIRE(model->variableCount() == 8);  // seven arm joints and one finger; the other finger mimics it
    const Joint& joint8 = model->joint(static_cast<std::size_t>(model->jointIndex("panda_joint8")));
    CHECK(joint8.type == JointType::Fixed);
    CHECK(model->maxVelocity(0) == 2.175);
    CHECK(model->variableLower(3) == -3.0718);

    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 20; ++trial)
    {
        const std::vector<double> q = randomPositions(*model, rng);
        const auto all = poses(*model, q);
        const Eigen::Isometry3d flange = pandaFlangeDh(q.data());
        checkSame(pose(*model, all, "panda_link8"), flange);
        checkSame(pose(*model, all, "panda_hand"), flange * rotation(-M_PI / 4, Eigen::Vector3d::UnitZ()));
        const Eigen::Isometry3d hand = pose(*model, all, "panda_hand");
        checkSame(pose(*model, all, "panda_rightfinger"), hand * translation({0, -q[7], 0.0584}));
    }
    // Several collision shapes per link, links without any, a scaled mesh through package://.
    CHECK(shapeCount(*model, "panda_link1") == 3);
    CHECK(shapeCount(*model, "panda_link3") == 0);
    CHECK((extent(*model, "panda_link0", 0) - Eigen::Vector3d(0.2, 0.18, 0.14)).norm() < 1e-6);
}

TEST_CASE("UR10e in ur_description's form: transmissions, Gazebo, file:// and absolute mesh paths",
          "[robot][urdf][vendor]")
{
    const auto model = loadCorpus("ur_form.urdf");
    REQUIRE(model->variableCount() == 6);
    CHECK(model->variableNames().front() == "shoulder_pan_joint");
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 20; ++trial)
    {
        const std::vector<double> q = randomPositions(*model, rng);
        const auto all = poses(*model, q);
        const Eigen::Isometry3d base = pose(*model, all, "base_link_inertia");
        checkSame(base.inverse() * pose(*model, all, "tool0"), ur10eToolDh(q.data()), 1e-8);
        checkSame(pose(*model, all, "base"), rotation(M_PI, Eigen::Vector3d::UnitZ()));
    }
    CHECK((extent(*model, "base_link_inertia", 0) - Eigen::Vector3d(0.19, 0.19, 0.1)).norm() <
          1e-6);  // file://
    CHECK((extent(*model, "shoulder_link", 0) - Eigen::Vector3d(0.18, 0.18, 0.18)).norm() <
          1e-6);                                                                                // absolute
    CHECK((extent(*model, "wrist_1_link", 0) - Eigen::Vector3d(0.1, 0.1, 0.1)).norm() < 1e-6);  // package
    CHECK(shapeCount(*model, "tool0") == 0);
}

TEST_CASE("Kinova Gen3 + Robotiq gripper in kortex_description's form: unlimited continuous joints, mimics",
          "[robot][urdf][vendor]")
{
    const auto model = loadCorpus("kinova_form.urdf");
    REQUIRE(model->variableCount() == 8);  // 7 arm joints, finger_joint; the other gripper joints mimic
    const int actuator1 = model->variableIndex("Actuator1");
    const int actuator2 = model->variableIndex("Actuator2");
    CHECK(model->variableIsAngle(static_cast<std::size_t>(actuator1)));
    CHECK_FALSE(model->variableBounded(static_cast<std::size_t>(actuator1)));
    CHECK(model->variableBounded(static_cast<std::size_t>(actuator2)));
    CHECK(model->maxVelocity(static_cast<std::size_t>(actuator1)) == 1.3963);

    // The arm, origin by origin as the file gives them.
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> origins = {
        {{0, 0, 0.15643}, {3.1416, 2.7629E-18, -4.9305E-36}},
        {{0, 0.005375, -0.12838}, {1.5708, 2.1343E-17, -1.1102E-16}},
        {{0, -0.21038, -0.006375}, {-1.5708, 1.2326E-32, -2.9122E-16}},
        {{0, 0.006375, -0.21038}, {1.5708, -6.6954E-17, -1.6653E-16}},
        {{0, -0.20843, -0.006375}, {-1.5708, 2.2204E-16, -6.1629E-33}},
        {{0, 0.00017505, -0.10593}, {1.5708, 9.2076E-28, -8.2157E-15}},
        {{0, -0.10593, -0.00017505}, {-1.5708, -5.5511E-17, 9.6396E-17}}};
    const std::vector<double> arm{0.3, -0.7, 1.1, 1.9, -2.5, 0.4, 3.0};
    const double finger = 0.35;
    std::vector<std::pair<std::string, double>> set{{"finger_joint", finger}};
    for (int i = 0; i < 7; ++i)
        set.emplace_back("Actuator" + std::to_string(i + 1), arm[static_cast<std::size_t>(i)]);
    const auto all = poses(*model, positions(*model, set));
    Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < 7; ++i)
        expected = expected * urdfOrigin(origins[i].first, origins[i].second) *
                   rotation(arm[i], Eigen::Vector3d::UnitZ());
    checkSame(pose(*model, all, "Bracelet_Link"), expected);
    const Eigen::Isometry3d effector =
        expected * urdfOrigin({0, 0, -0.0615250000000001}, {3.14159265358979, 1.09937075168372E-32, 0});
    checkSame(pose(*model, all, "EndEffector_Link"), effector);

    // Mimics: multiplier -1; offset 0.1; and a mimic of that mimic (-1 * (q + 0.1)).
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    const Eigen::Isometry3d leftOuter =
        effector * urdfOrigin({0, -0.0306011, 0.054904}, {0, 0, M_PI}) * rotation(finger, x);
    checkSame(pose(*model, all, "left_outer_knuckle"), leftOuter);
    checkSame(pose(*model, all, "left_inner_finger"),
              leftOuter * urdfOrigin({0, 0.0376, 0.043}, {0, 0, 0}) * rotation(-finger, x));
    const Eigen::Isometry3d rightOuter =
        effector * urdfOrigin({0, 0.0306011, 0.054904}, {0, 0, 0}) * rotation(finger + 0.1, x);
    checkSame(pose(*model, all, "right_outer_knuckle"), rightOuter);
    checkSame(pose(*model, all, "right_inner_finger"),
              rightOuter * urdfOrigin({0, 0.0376, 0.043}, {0, 0, 0}) * rotation(-(finger + 0.1), x));
    // Upper-case .STL (an ASCII STL), scaled.
    CHECK((extent(*model, "ForeArm_Link", 0) - Eigen::Vector3d(0.09, 0.09, 0.1)).norm() < 1e-6);
}

TEST_CASE("Fetch in fetch_description's form: wheels, casters without limits, calibration, Gazebo contacts",
          "[robot][urdf][vendor]")
{
    const auto model = loadCorpus("fetch_form.urdf");
    // Wheel, caster, torso, shoulder pan and lift, upper-arm roll; the bellows mimic the torso.
    REQUIRE(model->variableCount() == 6);
    CHECK(model->variableIndex("bellows_joint") == -1);
    CHECK(model->variableIsAngle(static_cast<std::size_t>(model->variableIndex("fl_caster_joint"))));
    CHECK(model->maxVelocity(static_cast<std::size_t>(model->variableIndex("fl_caster_joint"))) == 0.0);
    CHECK(model->variableUpper(static_cast<std::size_t>(model->variableIndex("torso_lift_joint"))) ==
          0.38615);

    const double torso = 0.2, pan = 0.5, lift = -0.4, roll = 1.2, wheel = 2.0;
    const auto all = poses(*model, positions(*model, {{"torso_lift_joint", torso},
                                                      {"shoulder_pan_joint", pan},
                                                      {"shoulder_lift_joint", lift},
                                                      {"upperarm_roll_joint", roll},
                                                      {"r_wheel_joint", wheel}}));
    const Eigen::Isometry3d torsoPose =
        urdfOrigin({-0.086875, 0, 0.37743}, {-6.123e-17, 0, 0}) * translation({0, 0, torso});
    checkSame(pose(*model, all, "torso_lift_link"), torsoPose);
    checkSame(pose(*model, all, "bellows_link"), torsoPose * translation({0, 0, -0.5 * torso}));
    const Eigen::Isometry3d roll_ =
        torsoPose * translation({0.119525, 0, 0.34858}) * rotation(pan, Eigen::Vector3d::UnitZ()) *
        translation({0.117, 0, 0.0599999999999999}) * rotation(lift, Eigen::Vector3d::UnitY()) *
        translation({0.219, 0, 0}) * rotation(roll, Eigen::Vector3d::UnitX());
    checkSame(pose(*model, all, "upperarm_roll_link"), roll_);
    checkSame(pose(*model, all, "r_wheel_link"),
              translation({0.0012914, -0.18738, 0.055325}) * rotation(wheel, Eigen::Vector3d::UnitY()));
    CHECK(shapeCount(*model, "base_link") == 2);
    CHECK(shapeCount(*model, "head_camera_link") == 0);
    CHECK((extent(*model, "base_link", 0) - Eigen::Vector3d(0.5, 0.5, 0.3)).norm() < 1e-6);
}

TEST_CASE("PR2-like robot: floating joint with a zero axis, old transmissions, Collada in millimetres",
          "[robot][urdf][vendor]")
{
    const auto model = loadCorpus("pr2_form.urdf");
    // Floating base (7), caster, torso, shoulder, one finger (the other mimics it).
    REQUIRE(model->variableCount() == 11);
    const double torso = 0.1, pan = -0.6, finger = 0.3, caster = 1.0;
    std::vector<double> q = positions(*model, {{"world_joint/trans_x", 1.5},
                                               {"world_joint/trans_y", -2.0},
                                               {"world_joint/rot_z", std::sin(0.25)},
                                               {"world_joint/rot_w", std::cos(0.25)},
                                               {"torso_lift_joint", torso},
                                               {"r_shoulder_pan_joint", pan},
                                               {"r_gripper_l_finger_joint", finger},
                                               {"fl_caster_rotation_joint", caster}});
    const auto all = poses(*model, q);
    const Eigen::Isometry3d footprint = translation({1.5, -2.0, 0}) * rotation(0.5, Eigen::Vector3d::UnitZ());
    checkSame(pose(*model, all, "base_footprint"), footprint);
    const Eigen::Isometry3d base = footprint * translation({0, 0, 0.051});
    checkSame(pose(*model, all, "fl_caster_rotation_link"),
              base * translation({0.2246, 0.2246, 0.0282}) * rotation(caster, Eigen::Vector3d::UnitZ()));
    const Eigen::Isometry3d shoulder = base * translation({-0.05, 0, 0.739675 + torso}) *
                                       translation({0, -0.188, 0}) * rotation(pan, Eigen::Vector3d::UnitZ());
    checkSame(pose(*model, all, "r_shoulder_pan_link"), shoulder);
    checkSame(pose(*model, all, "r_gripper_r_finger_link"),
              shoulder * translation({0.4, -0.01, 0}) * rotation(finger, -Eigen::Vector3d::UnitZ()));
    // The 100 mm Collada cube becomes 0.1 m, then the URDF scale applies.
    CHECK((extent(*model, "base_link", 0) - Eigen::Vector3d(0.65, 0.65, 0.2)).norm() < 1e-6);
}

TEST_CASE("Ridgeback in Clearpath's form: planar base, wheels without limits, axis with rpy, file:// mesh",
          "[robot][urdf][vendor]")
{
    const auto model = loadCorpus("clearpath_form.urdf");
    REQUIRE(model->variableCount() == 5);  // planar x, y, theta and two wheels
    const auto all = poses(*model, positions(*model, {{"base_planar/x", 0.4},
                                                      {"base_planar/y", -0.3},
                                                      {"base_planar/theta", 0.7},
                                                      {"front_left_wheel", -1.2}}));
    const Eigen::Isometry3d base = translation({0.4, -0.3, 0}) * rotation(0.7, Eigen::Vector3d::UnitZ());
    checkSame(pose(*model, all, "chassis_link"), base);
    checkSame(pose(*model, all, "front_left_wheel_link"),
              base * translation({0.319, 0.2755, 0.0759}) * rotation(-1.2, Eigen::Vector3d::UnitY()));
    checkSame(pose(*model, all, "imu_link"),
              base * urdfOrigin({0.2085, -0.2902, 0.1681}, {M_PI, 0, -M_PI / 2}));
    CHECK(shapeCount(*model, "chassis_link") == 2);
    CHECK((extent(*model, "chassis_link", 1) - Eigen::Vector3d(0.79, 0.64, 0.012)).norm() < 1e-6);
    CHECK(shapeCount(*model, "base_link") == 0);
}
